#include "solver/scene/scene_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "solver/dem/material.hpp"
#include "solver/dem/time_step.hpp"
#include "solver/physics/modified_cohesion.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_writer.hpp"
#include "solver/scene/table_reader.hpp"

namespace cgcm::scene {

namespace {

// Limits of the insertion methods (target phi), with the reason.
constexpr double kRandomMaxPhi = 0.35;       // random sequential addition jams near 0.38
constexpr double kLatticeMaxPhi = 0.52;      // simple cubic touches at pi/6 = 0.5236
constexpr double kRandomDenseMaxPhi = 0.62;  // overlap relaxation; rcp = 0.64

void apply_override(toml::value& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected table.key=value, e.g. --set material.d=150e-6");
  const std::string path = assignment.substr(0, eq);
  std::istringstream in("value = " + assignment.substr(eq + 1));
  toml::value parsed;
  try {
    refuse_literals_toml11_misreads(in.str(), "--set " + path);
    parsed = toml::parse(in, "--set " + path);
  } catch (const std::exception& e) {
    throw SceneError("--set " + assignment + ": the value is not valid TOML (strings need quotes: key=\"plain\")\n" +
                     e.what());
  }
  toml::value* node = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw SceneError("--set " + assignment + ": empty key in '" + path + "'");
    if (dot == std::string::npos) {
      node->as_table()[key] = parsed.as_table().at("value");
      return;
    }
    auto& table = node->as_table();
    if (table.count(key) == 0) table[key] = toml::table{};
    node = &table[key];
    if (!node->is_table()) throw SceneError("--set " + assignment + ": '" + key + "' is not a table");
    start = dot + 1;
  }
}

void read_material(TableReader& t, MaterialSpec& m) {
  m.d = t.required_number("d", Range::positive());
  m.d_min = t.number("d_min", 0.0, Range::non_negative());
  m.d_max = t.number("d_max", 0.0, Range::non_negative());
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
}

// Scene::text and ::hash: the validated scene written back with every choice the reader
// made from outside the file (the name from the file name, the seed's default, where the
// particle file is) made explicit, so the text runs the same simulation from any folder.
void record_effective_scene(toml::value& root, Scene& s) {
  auto& top = root.as_table();
  top["name"] = s.name;
  top["seed"] = static_cast<toml::integer>(s.seed);
  if (s.initial.kind == InitialKind::file) top["initial"].as_table()["file"] = s.initial.file.string();
  s.text = canonical_scene_text(root);
  s.hash = fnv1a(s.text);
}

// [shear] rate = gamma_dot (unit "1/s" or "1/tau_st"): homogeneous simple shear through the
// Lees-Edwards boundary. Neighbours then approach at ~ gamma_dot d, which the time step must
// resolve (max_impact_speed); the gas coupling and gravity have no sliding boundary.
void read_shear(TableReader& top, Scene& s, double tau) {
  auto sh = top.table("shear");
  if (!sh) return;
  const double unit = sh->choice("unit", 0, {"1/s", "1/tau_st"}) == 0 ? 1.0 : 1.0 / tau;
  s.shear.rate = sh->required_number("rate", {}) * unit;
  const double neighbour_speed = std::abs(s.shear.rate) * s.material.d;
  if (!std::isfinite(s.shear.rate) || neighbour_speed > s.time_step.max_impact_speed)
    throw SceneError(sh->where("rate") +
                     fmt::format(" = {:g} 1/s moves neighbours past each other at gamma_dot d = {:g} m/s, above "
                                 "[time_step] max_impact_speed = {:g} m/s that the time step resolves (allowed: "
                                 "|rate| <= {:g} 1/s, or raise max_impact_speed)",
                                 s.shear.rate, neighbour_speed, s.time_step.max_impact_speed,
                                 s.time_step.max_impact_speed / s.material.d));
  if (s.shear.rate != 0.0 && s.effects.gas)
    throw SceneError(sh->where("rate") + " with [effects] gas = true is not supported (the gas grid has no "
                                         "sliding boundary): a sheared scene is gas-free");
  if (s.shear.rate != 0.0 && s.effects.gravity)
    throw SceneError(sh->where("rate") + " with [effects] gravity = true is not supported (a gas-free periodic box "
                                         "would fall as a whole): a sheared scene has no gravity");
  sh->finish();
}

// [time_step] allow_dt_above_limit, or its old name i_know: still read, and noted in the
// scene's deprecations so that cgcm info and cgcm run say so; both at once is an error.
bool allow_dt_above_limit(TableReader& ts, std::vector<std::string>& deprecations) {
  if (!ts.has("i_know")) return ts.boolean("allow_dt_above_limit", false);
  if (ts.has("allow_dt_above_limit"))
    throw SceneError(ts.where("i_know") + " is the old name of allow_dt_above_limit: give only one of them");
  deprecations.push_back(ts.where("i_know") + " is the old name of allow_dt_above_limit (still read; rename it)");
  return ts.boolean("i_know", false);
}

}  // namespace

std::uint64_t fnv1a(const std::string& text) noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

double stokes_time(const Scene& s) noexcept {
  return s.material.rho_p * s.material.d * s.material.d / (18.0 * s.gas.mu_g);
}

Scene parse_scene(const std::string& text, const std::string& file_name, const std::vector<std::string>& overrides) {
  toml::value root;
  try {
    std::istringstream in(text);
    refuse_literals_toml11_misreads(text, file_name);
    root = toml::parse(in, file_name);
  } catch (const toml::syntax_error& e) {
    throw SceneError(std::string("scene is not valid TOML:\n") + e.what());
  }
  for (const auto& o : overrides) apply_override(root, o);

  Scene s;
  s.file = file_name;
  s.original_text = text;
  s.overrides = overrides;

  TableReader top(root, "");
  s.name = top.string("name", std::filesystem::path(file_name).stem().string());
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, (1ll << 62)));

  // [material] first: lengths elsewhere may be given in units of d.
  auto mat = top.table("material");
  if (!mat) throw SceneError(file_name + ": a scene needs a [material] table (d, rho_p, Y_soft, ...)");
  read_material(*mat, s.material);
  const double d = s.material.d;

  std::string cell_size_where = file_name + ": [gas] cell_size";
  if (auto g = top.table("gas")) {
    cell_size_where = g->where("cell_size");
    s.gas.rho_g = g->number("rho_g", s.gas.rho_g, Range::positive());
    s.gas.mu_g = g->number("mu_g", s.gas.mu_g, Range::positive());
    s.gas.cell_size = g->number("cell_size", 3.0, {1.0, 1e6}) * d;
    s.gas.drag = g->choice("drag", 0, {"wen_yu", "beetstra"}) == 0 ? DragLawName::wen_yu : DragLawName::beetstra;
    s.gas.coupling_interval = static_cast<int>(g->integer("coupling_interval", s.gas.coupling_interval, 1, 10000));
    g->finish();
  } else {
    s.gas.cell_size = 3.0 * d;
  }
  // Table 1's v_t, Fr_p and St_p (cgcm info, also for gas-free scenes) need settling particles.
  if (!(s.material.rho_p > s.gas.rho_g))
    throw SceneError(mat->where("rho_p") + fmt::format(" = {:g} kg/m^3 is not above the gas density rho_g = {:g} "
                                                       "kg/m^3: the particles must be denser than the gas",
                                                       s.material.rho_p, s.gas.rho_g));
  const double tau = stokes_time(s);

  auto dom = top.table("domain");
  if (!dom) throw SceneError(file_name + ": a scene needs a [domain] table (size = [x, y, z], unit = \"d\" | \"m\")");
  const bool in_d = dom->choice("unit", 0, {"d", "m"}) == 0;
  auto size = dom->triple("size", {0, 0, 0}, Range::positive());
  if (!dom->has("size"))
    throw SceneError(dom->where("size") + " is required: the box lengths, e.g. size = [40, 40, 160]");
  for (double& x : size) x *= in_d ? d : 1.0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(size[static_cast<std::size_t>(i)]))  // size in d times a huge d
      throw SceneError(dom->where("size") + fmt::format(": the box length along {} overflows in metres", "xyz"[i]));
    if (size[static_cast<std::size_t>(i)] < 4.0 * d)
      throw SceneError(dom->where("size") + fmt::format(": every box length must be at least 4 d (got {:g} d along {})",
                                                        size[static_cast<std::size_t>(i)] / d, "xyz"[i]));
  }
  s.domain.size = size;
  s.domain.periodic = dom->bool_triple("periodic", {true, true, true});
  if (!(s.domain.periodic[0] && s.domain.periodic[1] && s.domain.periodic[2]))
    throw SceneError(dom->where("periodic") +
                     ": only triply periodic boxes are supported (periodic = [true, true, true])");
  dom->finish();

  if (auto gr = top.table("gravity")) {
    const double g = gr->number("g", 9.81, Range::non_negative());
    auto dir = gr->triple("direction", {0, 0, -1}, {});
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (!(n > 0.0)) throw SceneError(gr->where("direction") + " must be a non-zero vector");
    if (!std::isfinite(n)) throw SceneError(gr->where("direction") + ": its length overflows; give a unit vector");
    for (std::size_t i = 0; i < 3; ++i) s.gravity[i] = g * dir[i] / n;
    gr->finish();
  }

  if (auto ef = top.table("effects")) {
    s.effects.gravity = ef->boolean("gravity", s.effects.gravity);
    s.effects.friction = ef->boolean("friction", s.effects.friction);
    s.effects.rotation = ef->boolean("rotation", s.effects.rotation);
    s.effects.cohesion = static_cast<Cohesion>(ef->choice("cohesion", 0, {"off", "plain", "modified"}));
    s.effects.gas = ef->boolean("gas", s.effects.gas);
    s.effects.pressure_gradient_force = ef->boolean("pressure_gradient_force", s.effects.pressure_gradient_force);
    if (s.effects.cohesion != Cohesion::off && !(s.material.A_real > 0.0))
      throw SceneError(ef->where("cohesion") +
                       " is on but [material] A_real is 0: give the Hamaker constant A_real [J]");
    if (s.effects.gas && !s.effects.pressure_gradient_force)
      throw SceneError(ef->where("pressure_gradient_force") +
                       " = false is not supported by the gas coupling of this version (the force on a particle "
                       "is -V_p grad p_g + f_d)");
    if (s.effects.gas && !top.has("gas"))
      throw SceneError(ef->where("gas") + " = true needs a [gas] table (rho_g, mu_g, cell_size, drag)");
    if (s.effects.cohesion == Cohesion::modified) {  // the soft-contact parameters the run will need
      try {
        (void)physics::solve_modified_cohesion(
            {s.material.Y_real, s.material.Y_soft, s.material.s_min_real, 0.5 * d, 0.5 * d});
      } catch (const std::exception& e) {
        throw SceneError(ef->where("cohesion") + " = \"modified\" has no soft-contact parameters for this [material] (" +
                         e.what() + ")");
      }
    }
    ef->finish();
  }

  if (auto in = top.table("initial")) {
    s.initial.kind = static_cast<InitialKind>(in->choice("kind", 0, {"random", "random_dense", "lattice", "file"}));
    if (s.initial.kind != InitialKind::file) {
      s.initial.phi = in->required_number("phi", {0.0, random_close_packing, true, true});
      const double limit = s.initial.kind == InitialKind::random    ? kRandomMaxPhi
                           : s.initial.kind == InitialKind::lattice ? kLatticeMaxPhi
                                                                    : kRandomDenseMaxPhi;
      if (s.initial.phi > limit)
        throw SceneError(
            in->where("phi") +
            fmt::format(" = {:g}: impossible insertion with kind = \"{}\" (at most {:g}; random sequential "
                        "addition jams near 0.38, a simple cubic lattice touches at 0.524); use kind = "
                        "\"random_dense\" (up to {:g})",
                        s.initial.phi, in->string("kind", "random"), limit, kRandomDenseMaxPhi));
    } else {
      const std::string f = in->string("file", "");
      if (f.empty()) throw SceneError(in->where("file") + " is required for kind = \"file\" (CSV x,y,z,r[,vx,vy,vz])");
      // absolute, so that the effective scene names the same file from any folder
      s.initial.file = std::filesystem::absolute(std::filesystem::path(file_name).parent_path() / f).lexically_normal();
      if (!std::filesystem::exists(s.initial.file))
        throw SceneError(in->where("file") + ": no such file " + s.initial.file.string());
    }
    s.initial.speed_rms = in->number("speed_rms", 0.0, Range::non_negative());
    s.initial.relax = in->boolean("relax", false);
    if (s.initial.relax && s.initial.kind != InitialKind::file)
      throw SceneError(in->where("relax") +
                       " is for kind = \"file\" (a random_dense start is always relaxed; random and lattice "
                       "starts have no overlaps)");
    in->finish();
  } else {
    throw SceneError(file_name + ": a scene needs an [initial] table (kind, phi)");
  }

  if (auto ts = top.table("time_step")) {
    s.time_step.rule =
        ts->choice("rule", 0, {"auto", "explicit"}) == 0 ? TimeStepRule::automatic : TimeStepRule::explicit_dt;
    s.time_step.safety = ts->number("safety", s.time_step.safety, {0.0, 1.0, true, false});
    s.time_step.max_impact_speed = ts->number("max_impact_speed", s.time_step.max_impact_speed, Range::positive());
    s.time_step.allow_dt_above_limit = allow_dt_above_limit(*ts, s.deprecations);
    if (s.time_step.rule == TimeStepRule::explicit_dt)
      s.time_step.dt = ts->required_number("dt", Range::positive());
    else if (ts->has("dt"))
      throw SceneError(ts->where("dt") + " is only used with rule = \"explicit\"");
    // An explicit dt against the stability limit of the material (t_c/10, 0.2 t_Rayleigh).
    if (s.time_step.rule == TimeStepRule::explicit_dt) {
      const dem::MaterialTable mats(
          {dem::Material{s.material.Y_soft, s.material.nu, s.material.e_p, s.material.mu_p, s.material.rho_p}});
      const double r_min = 0.5 * (s.material.d_min > 0.0 ? s.material.d_min : s.material.d);
      const auto lim = dem::time_step_limit(mats, r_min, s.time_step.max_impact_speed, s.time_step.safety);
      if (s.time_step.dt > lim.limit && !s.time_step.allow_dt_above_limit)
        throw SceneError(
            fmt::format("{} = {:g} s is above the stability limit {:g} s (min of t_c/10 = {:g} s at "
                        "max_impact_speed = {:g} m/s and 0.2 t_Rayleigh = {:g} s); lower dt or set allow_dt_above_limit = true",
                        ts->where("dt"), s.time_step.dt, lim.limit, 0.1 * lim.hertz_time, s.time_step.max_impact_speed,
                        0.2 * lim.rayleigh_time));
    }
    ts->finish();
  }

  read_shear(top, s, tau);

  auto run = top.table("run");
  if (!run) throw SceneError(file_name + ": a scene needs a [run] table (duration, unit = \"s\" | \"tau_st\")");
  const double unit = run->choice("unit", 0, {"s", "tau_st"}) == 0 ? 1.0 : tau;
  s.run.duration = run->required_number("duration", Range::positive()) * unit;
  // left out: one snapshot at the end; given, it must be > 0 (0 would mean a snapshot every step)
  s.run.snapshot_interval = run->number("snapshot_interval", 0.0, Range::positive()) * unit;
  // in tau_st the product can leave the doubles (huge or vanishing tau_p^St)
  for (const char* key : {"duration", "snapshot_interval"}) {
    const double t = key[0] == 'd' ? s.run.duration : s.run.snapshot_interval;
    if (run->has(key) && !(std::isfinite(t) && t > 0.0))
      throw SceneError(run->where(key) + fmt::format(" is {:g} s in seconds: not a usable time", t));
  }
  s.run.vtk = run->boolean("vtk", true);
  s.run.hdf5 = run->boolean("hdf5", true);
  run->finish();
  top.finish();

  if (s.effects.gas) {  // the gas grid must tile the periodic box (checked here so `cgcm info` says it too)
    for (std::size_t k = 0; k < 3; ++k) {
      const double n = s.domain.size[k] / s.gas.cell_size;
      if (std::abs(n - std::round(n)) > 1e-9 * n || std::round(n) < 1.0)
        throw SceneError(fmt::format("{} = {:g} d does not divide the box length {:g} d along {} (choose a box length "
                                     "that is a multiple of the cell size)",
                                     cell_size_where, s.gas.cell_size / d, s.domain.size[k] / d, "xyz"[k]));
    }
    // the limits of gas::Grid (int per axis, 32-bit cell index)
    double cells = 1.0;
    for (std::size_t k = 0; k < 3; ++k) cells *= std::round(s.domain.size[k] / s.gas.cell_size);
    if (cells > 4294967295.0)
      throw SceneError(fmt::format("{}: the gas grid would have {:.3g} cells, more than the 2^32 - 1 it can index",
                                   cell_size_where, cells));
  }
  record_effective_scene(root, s);
  return s;
}

Scene parse_recorded_scene(const std::string& recorded_text, const std::string& file_name) {
  // outputs of older versions: the file followed by "\n# --set <override>" per override
  std::string text = recorded_text;
  std::vector<std::string> overrides;
  const std::string marker = "\n# --set ";
  while (true) {
    const auto pos = text.rfind(marker);
    if (pos == std::string::npos || text.find('\n', pos + 1) != std::string::npos) break;
    overrides.push_back(text.substr(pos + marker.size()));
    text.resize(pos);
  }
  std::reverse(overrides.begin(), overrides.end());
  return parse_scene(text, file_name, overrides);
}

Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(), overrides);
}

}  // namespace cgcm::scene
