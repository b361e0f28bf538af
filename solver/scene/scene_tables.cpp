#include "solver/scene/scene_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "solver/dem/effects_law.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/time_step.hpp"
#include "solver/physics/modified_cohesion.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"

namespace cgcm::scene::detail {

namespace {

// Limits of the insertion methods (target phi), with the reason.
constexpr double kRandomMaxPhi = 0.35;       // random sequential addition jams near 0.38
constexpr double kLatticeMaxPhi = 0.52;      // simple cubic touches at pi/6 = 0.5236
constexpr double kRandomDenseMaxPhi = 0.62;  // overlap relaxation; rcp = 0.64

// A table the scene cannot do without; `what` lists its keys for the message.
TableReader required_table(TableReader& top, const Scene& s, const char* key, const char* article, const char* what) {
  auto t = top.table(key);
  if (!t) throw SceneError(fmt::format("{}: a scene needs {} [{}] table ({})", s.file.string(), article, key, what));
  return std::move(*t);
}

// [effects] cohesion = "modified": the soft-contact parameters of eqs. (2.11)-(2.12) the run
// will need must exist for this [material].
void check_modified_cohesion(const TableReader& ef, const Scene& s) {
  const double r = 0.5 * s.material.d;
  try {
    (void)physics::solve_modified_cohesion({s.material.Y_real, s.material.Y_soft, s.material.s_min_real, r, r});
  } catch (const std::exception& e) {
    throw SceneError(ef.where("cohesion") + " = \"modified\" has no soft-contact parameters for this [material] (" +
                     e.what() + ")");
  }
}

// [initial] phi for the insertion kinds that fill the box to a target solid fraction.
void read_target_phi(TableReader& in, Scene& s) {
  s.initial.phi = in.required_number("phi", {0.0, random_close_packing, true, true});
  const double limit = s.initial.kind == InitialKind::random    ? kRandomMaxPhi
                       : s.initial.kind == InitialKind::lattice ? kLatticeMaxPhi
                                                                : kRandomDenseMaxPhi;
  if (s.initial.phi > limit)
    throw SceneError(in.where("phi") +
                     fmt::format(" = {:g}: impossible insertion with kind = \"{}\" (at most {:g}; random sequential "
                                 "addition jams near 0.38, a simple cubic lattice touches at 0.524); use kind = "
                                 "\"random_dense\" (up to {:g})",
                                 s.initial.phi, in.string("kind", "random"), limit, kRandomDenseMaxPhi));
}

// [initial] file for kind = "file": absolute, so that the effective scene names the same
// file from any folder.
void read_particle_file_name(TableReader& in, Scene& s) {
  const std::string f = in.string("file", "");
  if (f.empty()) throw SceneError(in.where("file") + " is required for kind = \"file\" (CSV x,y,z,r[,vx,vy,vz])");
  s.initial.file = std::filesystem::absolute(s.file.parent_path() / f).lexically_normal();
  if (!std::filesystem::exists(s.initial.file))
    throw SceneError(in.where("file") + ": no such file " + s.initial.file.string());
}

// [time_step] allow_dt_above_limit, or its old name i_know: still read, and noted in the
// scene's deprecations so that cgcm info and cgcm run say so; both at once is an error.
bool allow_dt_above_limit(TableReader& ts, bool fallback, std::vector<std::string>& deprecations) {
  if (!ts.has("i_know")) return ts.boolean("allow_dt_above_limit", fallback);
  if (ts.has("allow_dt_above_limit"))
    throw SceneError(ts.where("i_know") + " is the old name of allow_dt_above_limit: give only one of them");
  deprecations.push_back(ts.where("i_know") + " is the old name of allow_dt_above_limit (still read; rename it)");
  return ts.boolean("i_know", fallback);
}

// An explicit dt against the stability limit of the material (t_c/10, 0.2 t_Rayleigh).
void check_explicit_dt(const TableReader& ts, const Scene& s) {
  const auto& m = s.material;
  const dem::MaterialTable mats({dem::Material{m.Y_soft, m.nu, m.e_p, m.mu_p, m.rho_p}});
  const double r_min = 0.5 * (m.d_min > 0.0 ? m.d_min : m.d);
  const auto lim = dem::time_step_limit(mats, r_min, s.time_step.max_impact_speed, s.time_step.safety);
  if (s.time_step.dt > lim.limit && !s.time_step.allow_dt_above_limit)
    throw SceneError(fmt::format(
        "{} = {:g} s is above the stability limit {:g} s (min of t_c/10 = {:g} s at "
        "max_impact_speed = {:g} m/s and 0.2 t_Rayleigh = {:g} s); lower dt or set allow_dt_above_limit = true",
        ts.where("dt"), s.time_step.dt, lim.limit, 0.1 * lim.hertz_time, s.time_step.max_impact_speed,
        0.2 * lim.rayleigh_time));
}

}  // namespace

TableReader read_material(TableReader& top, Scene& s) {
  auto t = required_table(top, s, "material", "a", "d, rho_p, Y_soft, ...");
  MaterialSpec& m = s.material;
  m.d = t.required_number("d", Range::positive());
  m.d_min = t.number("d_min", m.d_min, Range::non_negative());
  m.d_max = t.number("d_max", m.d_max, Range::non_negative());
  if ((m.d_min > 0.0) != (m.d_max > 0.0))
    throw SceneError(t.where("d_min") + ": give both d_min and d_max for a polydisperse material, or neither");
  if (m.d_min > 0.0 && !(m.d_min <= m.d && m.d <= m.d_max))
    throw SceneError(t.where("d_min") +
                     fmt::format(": need d_min <= d <= d_max (got {:g} <= {:g} <= {:g})", m.d_min, m.d, m.d_max));
  m.rho_p = t.number("rho_p", m.rho_p, Range::positive());
  m.Y_real = t.number("Y_real", m.Y_real, Range::positive());
  m.Y_soft = t.number("Y_soft", m.Y_soft, Range::positive());
  if (m.Y_soft > m.Y_real)
    throw SceneError(t.where("Y_soft") + fmt::format(" = {:g} Pa exceeds Y_real = {:g} Pa: the simulation modulus Y^S "
                                                     "must not be stiffer than the real one",
                                                     m.Y_soft, m.Y_real));
  m.nu = t.number("nu", m.nu, {-1.0, 0.5, true, true});
  m.e_p = t.number("e_p", m.e_p, {0.0, 1.0, true, false});
  m.mu_p = t.number("mu_p", m.mu_p, Range::non_negative());
  m.A_real = t.number("A_real", m.A_real, Range::non_negative());
  m.s_min_real = t.number("s_min_real", m.s_min_real, Range::positive());
  t.finish();
  return t;
}

std::string read_gas(TableReader& top, Scene& s) {
  const double d = s.material.d;
  auto g = top.table("gas");
  if (!g) {
    s.gas.cell_size = GasSpec::default_cell_size_d * d;
    return s.file.string() + ": [gas] cell_size";
  }
  s.gas.rho_g = g->number("rho_g", s.gas.rho_g, Range::positive());
  s.gas.mu_g = g->number("mu_g", s.gas.mu_g, Range::positive());
  s.gas.cell_size = g->number("cell_size", GasSpec::default_cell_size_d, {1.0, 1e6}) * d;
  s.gas.drag = g->choice("drag", 0, {"wen_yu", "beetstra"}) == 0 ? DragLawName::wen_yu : DragLawName::beetstra;
  s.gas.dem_steps_per_gas_step = static_cast<int>(g->integer("coupling_interval", s.gas.dem_steps_per_gas_step, 1, 10000));
  g->finish();
  return g->where("cell_size");
}

void check_denser_than_gas(const TableReader& material, const Scene& s) {
  if (!(s.material.rho_p > s.gas.rho_g))
    throw SceneError(material.where("rho_p") + fmt::format(" = {:g} kg/m^3 is not above the gas density rho_g = {:g} "
                                                           "kg/m^3: the particles must be denser than the gas",
                                                           s.material.rho_p, s.gas.rho_g));
}

void read_domain(TableReader& top, Scene& s) {
  const double d = s.material.d;
  auto dom = required_table(top, s, "domain", "a", "size = [x, y, z], unit = \"d\" | \"m\"");
  const bool in_d = dom.choice("unit", 0, {"d", "m"}) == 0;
  auto size = dom.triple("size", {0, 0, 0}, Range::positive());
  if (!dom.has("size"))
    throw SceneError(dom.where("size") + " is required: the box lengths, e.g. size = [40, 40, 160]");
  for (double& x : size) x *= in_d ? d : 1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!std::isfinite(size[k]))  // size in d times a huge d
      throw SceneError(dom.where("size") + fmt::format(": the box length along {} overflows in metres", "xyz"[k]));
    if (size[k] < 4.0 * d)
      throw SceneError(dom.where("size") + fmt::format(": every box length must be at least 4 d (got {:g} d along {})",
                                                       size[k] / d, "xyz"[k]));
  }
  s.domain.size = size;
  s.domain.periodic = dom.bool_triple("periodic", s.domain.periodic);
  if (!(s.domain.periodic[0] && s.domain.periodic[1] && s.domain.periodic[2]))
    throw SceneError(dom.where("periodic") +
                     ": only triply periodic boxes are supported (periodic = [true, true, true])");
  dom.finish();
}

void read_gravity(TableReader& top, Scene& s) {
  auto gr = top.table("gravity");
  if (!gr) return;
  const double g = gr->number("g", kStandardGravity, Range::non_negative());
  auto dir = gr->triple("direction", {0, 0, -1}, {});
  const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(n > 0.0)) throw SceneError(gr->where("direction") + " must be a non-zero vector");
  if (!std::isfinite(n)) throw SceneError(gr->where("direction") + ": its length overflows; give a unit vector");
  for (std::size_t i = 0; i < 3; ++i) s.gravity[i] = g * dir[i] / n;
  gr->finish();
}

void read_effects(TableReader& top, Scene& s) {
  auto ef = top.table("effects");
  if (!ef) return;
  s.effects.gravity = ef->boolean("gravity", s.effects.gravity);
  s.effects.friction = ef->boolean("friction", s.effects.friction);
  s.effects.rotation = ef->boolean("rotation", s.effects.rotation);
  // the TOML names of Cohesion's values, in order ("off" is Cohesion::none)
  s.effects.cohesion = static_cast<Cohesion>(ef->choice("cohesion", 0, {"off", "plain", "modified"}));
  s.effects.gas = ef->boolean("gas", s.effects.gas);
  s.effects.pressure_gradient_force = ef->boolean("pressure_gradient_force", s.effects.pressure_gradient_force);
  if (s.effects.cohesion != Cohesion::none && !(s.material.A_real > 0.0))
    throw SceneError(ef->where("cohesion") + " is on but [material] A_real is 0: give the Hamaker constant A_real [J]");
  if (s.effects.gas && !s.effects.pressure_gradient_force)
    throw SceneError(ef->where("pressure_gradient_force") +
                     " = false is not supported by the gas coupling of this version (the force on a particle "
                     "is -V_p grad p_g + f_d)");
  if (s.effects.gas && !top.has("gas"))
    throw SceneError(ef->where("gas") + " = true needs a [gas] table (rho_g, mu_g, cell_size, drag)");
  if (s.effects.cohesion == Cohesion::modified) check_modified_cohesion(*ef, s);
  ef->finish();
}

void read_initial(TableReader& top, Scene& s) {
  auto in = required_table(top, s, "initial", "an", "kind, phi");
  s.initial.kind = static_cast<InitialKind>(in.choice("kind", 0, {"random", "random_dense", "lattice", "file"}));
  if (s.initial.kind != InitialKind::file)
    read_target_phi(in, s);
  else
    read_particle_file_name(in, s);
  s.initial.speed_rms = in.number("speed_rms", s.initial.speed_rms, Range::non_negative());
  s.initial.relax = in.boolean("relax", s.initial.relax);
  if (s.initial.relax && s.initial.kind != InitialKind::file)
    throw SceneError(in.where("relax") +
                     " is for kind = \"file\" (a random_dense start is always relaxed; random and lattice "
                     "starts have no overlaps)");
  in.finish();
}

void read_time_step(TableReader& top, Scene& s) {
  auto ts = top.table("time_step");
  if (!ts) return;
  TimeStepSpec& t = s.time_step;
  t.rule = ts->choice("rule", 0, {"auto", "explicit"}) == 0 ? TimeStepRule::automatic : TimeStepRule::explicit_dt;
  t.safety = ts->number("safety", t.safety, {0.0, 1.0, true, false});
  t.max_impact_speed = ts->number("max_impact_speed", t.max_impact_speed, Range::positive());
  t.allow_dt_above_limit = allow_dt_above_limit(*ts, t.allow_dt_above_limit, s.deprecations);
  if (t.rule == TimeStepRule::explicit_dt)
    t.dt = ts->required_number("dt", Range::positive());
  else if (ts->has("dt"))
    throw SceneError(ts->where("dt") + " is only used with rule = \"explicit\"");
  if (t.rule == TimeStepRule::explicit_dt) check_explicit_dt(*ts, s);
  ts->finish();
}

// [shear] rate = gamma_dot (unit "1/s" or "1/tau_st"): homogeneous simple shear through the
// Lees-Edwards boundary. Neighbours then approach at ~ gamma_dot d, which the time step must
// resolve (max_impact_speed); the gas coupling and gravity have no sliding boundary.
// stress = tau_a [Pa] makes it stress-controlled (rate: the start's, not zero), with
// plate_mass (in the particles' mass per area of the sliding face) and control_interval.
void read_shear(TableReader& top, Scene& s, double tau) {
  auto sh = top.table("shear");
  if (!sh) return;
  const double unit = sh->choice("unit", 0, {"1/s", "1/tau_st"}) == 0 ? 1.0 : 1.0 / tau;
  s.shear.rate = sh->required_number("rate", {}) * unit;
  if (sh->has("stress")) {
    s.shear.stress = sh->required_number("stress", {});
    if (!std::isfinite(*s.shear.stress))
      throw SceneError(sh->where("stress") + " must be a finite shear stress in Pa");
    if (s.shear.rate == 0.0)
      throw SceneError(sh->where("rate") +
                       " = 0 with a stress: a stress-controlled box starts sliding at a non-zero rate (e.g. 1 1/s; "
                       "under a stress below the yield stress it comes to rest from there)");
    s.shear.plate_mass = sh->number("plate_mass", s.shear.plate_mass, Range::positive());
    s.shear.control_interval =
        static_cast<std::uint64_t>(sh->integer("control_interval", static_cast<long long>(s.shear.control_interval), 1, 1000000));
  } else {
    for (const char* key : {"plate_mass", "control_interval"})
      if (sh->has(key)) throw SceneError(sh->where(key) + " is only used with a stress (stress-controlled shear)");
  }
  const double neighbour_speed = std::abs(s.shear.rate) * s.material.d;
  if (!std::isfinite(s.shear.rate) || !(std::abs(s.shear.rate) <= resolved_shear_rate(s)))
    throw SceneError(sh->where("rate") +
                     fmt::format(" = {:g} 1/s moves neighbours past each other at gamma_dot d = {:g} m/s, above "
                                 "[time_step] max_impact_speed = {:g} m/s that the time step resolves (allowed: "
                                 "|rate| <= {:g} 1/s, or raise max_impact_speed)",
                                 s.shear.rate, neighbour_speed, s.time_step.max_impact_speed, resolved_shear_rate(s)));
  if (s.shear.rate != 0.0 && s.effects.gas)
    throw SceneError(sh->where("rate") +
                     " with [effects] gas = true is not supported (the gas grid has no "
                     "sliding boundary): a sheared scene is gas-free");
  if (s.shear.rate != 0.0 && s.effects.gravity)
    throw SceneError(sh->where("rate") +
                     " with [effects] gravity = true is not supported (a gas-free periodic box "
                     "would fall as a whole): a sheared scene has no gravity");
  sh->finish();
}

// [neighbour] skin (in particle diameters): the ghost shell of range + skin must fit twice in
// every box length (PeriodicBox::make_ghosts), which bounds the skin from above.
void read_neighbour(TableReader& top, Scene& s) {
  auto nb = top.table("neighbour");
  if (!nb) return;
  dem::Effects e;
  e.friction = s.effects.friction;
  e.cohesion = s.effects.cohesion == Cohesion::none ? dem::CohesionModel::none : dem::CohesionModel::plain;
  const double range = dem::range_factor(e);  // interaction range / (r_i + r_j): 1, or 1.25 with cohesion
  const double shortest = std::min({s.domain.size[0], s.domain.size[1], s.domain.size[2]}) / s.material.d;
  const double most = 0.5 * shortest - range;
  s.neighbour.skin = nb->number("skin", s.neighbour.skin, {0.0, most, true, false});
  nb->finish();
}

void read_run(TableReader& top, Scene& s, double tau) {
  auto run = required_table(top, s, "run", "a", "duration, unit = \"s\" | \"tau_st\"");
  const double unit = run.choice("unit", 0, {"s", "tau_st"}) == 0 ? 1.0 : tau;
  s.run.duration = run.required_number("duration", Range::positive()) * unit;
  // left out: one snapshot at the end; given, it must be > 0 (0 would mean a snapshot every step)
  s.run.snapshot_interval = run.number("snapshot_interval", s.run.snapshot_interval, Range::positive()) * unit;
  // in tau_st the product can leave the doubles (huge or vanishing tau_p^St)
  for (const char* key : {"duration", "snapshot_interval"}) {
    const double t = key[0] == 'd' ? s.run.duration : s.run.snapshot_interval;
    if (run.has(key) && !(std::isfinite(t) && t > 0.0))
      throw SceneError(run.where(key) + fmt::format(" is {:g} s in seconds: not a usable time", t));
  }
  s.run.vtk = run.boolean("vtk", s.run.vtk);
  s.run.hdf5 = run.boolean("hdf5", s.run.hdf5);
  run.finish();
}

}  // namespace cgcm::scene::detail
