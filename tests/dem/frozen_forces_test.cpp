// Frozen force regression for the DEM contact code, in the style of LAMMPS' force-style
// unit tests: a small deterministic configuration is stepped a few times and every
// per-particle force, torque, position, velocity and angular velocity, every recorded
// pair force and the total contact virial are compared with a reference stored in
// tests/dem/frozen_forces.json. Its purpose is to keep refactors of the contact code
// (pair laws, kernel, history storage, ghosts) honest: any change of the numbers beyond
// round-off fails, naming the particle (by id) or pair and the component.
//
// Regenerating the reference (only after a deliberate change of the physics; say why in
// the commit):
//     CGCM_REGENERATE_FROZEN=1 build/tests/dem/dem_frozen_forces_test
// rewrites tests/dem/frozen_forces.json (the source-tree file), checks that it reads back
// bit for bit (every number is written as the shortest decimal that parses to the same
// double, at most 17 significant digits) and then compares against it.
//
// The committed reference was generated with the code of commit 27ef3ea (solver/dem
// unmodified), g++ 12.2 -O3 (Release), x86-64 without FMA contraction.
//
// Configuration (built here from explicit formulas on raw std::mt19937_64 output, not
// by the scene/insertion code, so the reference does not move when insertion changes):
// 4 x 4 rows of 4 particles along x in a periodic box; each row is a closed chain
// around the x period whose links are chosen as contacts (overlap 0.1-2 % of
// r_i + r_j), near gaps below s_min^S of the modified model, or gaps inside the cohesion
// range; rows are 2.3 r0 apart in y and z, so neighbouring rows interact laterally
// (cohesion range, a few contacts) and across the y and z faces. Two materials,
// radii 0.85-1.15 r0 (0.8-1.2 r0 for the chain-closing particle), random velocities
// (|v_k| < 0.05 m/s) and angular velocities (r |omega_k| < 0.05 m/s). Three effect sets:
// friction + rotation with cohesion none / plain / modified. 20 steps of an explicit dt
// with a small skin (5 neighbour-list rebuilds, i.e. particle re-sorting and history
// stash/restore, inside the 20 steps); the pair list and virial are recorded in the last
// step. Initially: 64 particles, 45 contacts (overlap 0.11-1.98 %), 6 gaps below
// s_min^S, 110 gaps in the cohesion range, 43 interacting pairs across a face. After 20
// steps: 49 contacts (17 sliding on the Coulomb cap, 32 sticking), 111 cohesion-only
// pairs, 43 pairs across a face (ConfigurationCoversTheContactCode prints and bounds them).
//
// Tolerances: components agree to 1e-12 relative to the largest magnitude of that
// quantity (max |F| over the particles for forces, max |T| for torques, L for positions,
// ...); a pair force to 1e-12 |f_ij| of that pair (so cohesion-only pairs, whose forces
// are ~1e-7 of a contact force, are checked at their own scale).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/dem/system.hpp"

#ifndef CGCM_FROZEN_FORCES_JSON
#error "CGCM_FROZEN_FORCES_JSON (path of tests/dem/frozen_forces.json) must be defined"
#endif

namespace cgcm::dem {
namespace {

using nlohmann::json;

constexpr double r0 = 37.5e-6;       // mean radius [m]
constexpr double row_gap = 2.3 * r0;  // distance between neighbouring rows in y and z
constexpr int n_rows = 4, per_row = 4;
constexpr double box_x = 7.9 * r0;  // the x period every row closes around
constexpr std::size_t n_steps = 20;
constexpr double dt = 3.5e-7;  // near the default step (Rayleigh-limited, 3.67e-7 s); explicit: the reference must not move with the time-step formulas

// Uniform in [0, 1) from the top 53 bits: std::uniform_real_distribution is
// implementation-defined, mt19937_64's output sequence is not.
struct Uniform {
  std::mt19937_64 g;
  explicit Uniform(std::uint64_t seed) : g(seed) {}
  double operator()() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
};

const char* name(CohesionModel c) {
  switch (c) {
    case CohesionModel::none: return "none";
    case CohesionModel::plain: return "plain";
    case CohesionModel::modified: return "modified";
  }
  return "?";
}

SystemConfig config(CohesionModel coh) {
  SystemConfig c;
  c.box.length = {box_x, n_rows * row_gap, n_rows * row_gap};
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, 1500}, Material{5e6, 0.3, 0.7, 0.3, 2500}};
  c.effects = {true, true, coh};
  c.plain_vdw = {1e-19, 1e-9};
  c.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
  c.dt = dt;
  c.max_impact_speed = 1.0;
  c.skin_fraction = 0.004;  // rebuild every few steps: re-sorting and history stash/restore get exercised
  return c;
}

// Link fraction f: centre distance = (r_a + r_b)(1 - f); f > 0 overlaps.
double draw_link(Uniform& u) {
  const double kind = u(), a = u();
  if (kind < 0.6) return 0.001 + 0.019 * a;      // contact, overlap 0.1-2 %
  if (kind < 0.75) return -(0.0005 + 0.001 * a);  // gap 0.04-0.11 um: below s_min^S = 0.164 um
  return -(0.02 + 0.12 * a);                      // gap 2-14 %: within s_max = 25 %
}

Particles build_particles() {
  Uniform u(20261213);
  Particles p;
  const PeriodicBox box = config(CohesionModel::none).box;
  std::uint32_t id = 100;
  for (int iz = 0; iz < n_rows; ++iz)
    for (int iy = 0; iy < n_rows; ++iy) {
      const double yc = (iy + 0.5) * row_gap, zc = (iz + 0.5) * row_gap;
      // Draw a closed chain; the last radius is solved for so that the closing link (the
      // one back to the first particle's image one period on) has its drawn fraction.
      // Rows whose last radius falls outside [0.8, 1.2] r0 are drawn again.
      for (;;) {
        double r[per_row], f[per_row], y[per_row], z[per_row];
        for (int k = 0; k < per_row; ++k) {
          r[k] = r0 * (0.85 + 0.3 * u());
          f[k] = draw_link(u);
          y[k] = yc + 0.06 * r0 * (u() - 0.5);
          z[k] = zc + 0.06 * r0 * (u() - 0.5);
        }
        const double x0 = box_x * u();
        const auto dx = [&](int a, int b, double ra, double rb, double fab) {
          const double dd = (ra + rb) * (1.0 - fab);
          return std::sqrt(dd * dd - (y[a] - y[b]) * (y[a] - y[b]) - (z[a] - z[b]) * (z[a] - z[b]));
        };
        // closing error as a function of the last radius: increasing in r_last
        const auto closing = [&](double r_last) {
          double len = 0.0;
          for (int k = 0; k + 2 < per_row; ++k) len += dx(k, k + 1, r[k], r[k + 1], f[k]);
          len += dx(per_row - 2, per_row - 1, r[per_row - 2], r_last, f[per_row - 2]);
          len += dx(per_row - 1, 0, r_last, r[0], f[per_row - 1]);
          return len - box_x;
        };
        double lo = 0.5 * r0, hi = 1.5 * r0;
        if (closing(lo) > 0.0 || closing(hi) < 0.0) continue;
        for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (mid == lo || mid == hi) break;
          (closing(mid) < 0.0 ? lo : hi) = mid;
        }
        r[per_row - 1] = 0.5 * (lo + hi);
        if (r[per_row - 1] < 0.8 * r0 || r[per_row - 1] > 1.2 * r0) continue;
        double x = x0;
        for (int k = 0; k < per_row; ++k) {
          if (k > 0) x += dx(k - 1, k, r[k - 1], r[k], f[k - 1]);
          const std::uint32_t mat = u() < 0.4 ? 1u : 0u;
          const double rho = mat == 1 ? 2500.0 : 1500.0;
          const Vec3 v{0.05 * (2 * u() - 1), 0.05 * (2 * u() - 1), 0.05 * (2 * u() - 1)};
          const double ws = 0.05 / r[k];  // r |omega| up to ~0.05 m/s per component
          const Vec3 w{ws * (2 * u() - 1), ws * (2 * u() - 1), ws * (2 * u() - 1)};
          p.add(box.wrap({x, y[k], z[k]}), v, r[k], rho, mat, id, w);
          id += 3;  // non-contiguous ids: nothing may assume id == index
        }
        break;
      }
    }
  return p;
}

struct PairKey {
  std::uint32_t a, b;  // a < b (ids)
  auto operator<=>(const PairKey&) const = default;
};

struct Recorded {
  std::map<std::uint32_t, std::size_t> index_of_id;
  Particles p;
  std::vector<PairForce> pairs;
  std::uint64_t rebuilds = 0;
  PeriodicBox box;
};

Recorded run(CohesionModel coh) {
  System s(config(coh), build_particles());
  for (std::size_t k = 0; k + 1 < n_steps; ++k) s.step();
  Recorded out;
  s.step_and_record(out.pairs);
  out.p = s.particles();
  out.rebuilds = s.rebuilds();
  out.box = s.box();
  for (std::size_t i = 0; i < out.p.n_owned; ++i) out.index_of_id[out.p.id[i]] = i;
  return out;
}

json vec(const Vec3& a) { return json::array({a.x, a.y, a.z}); }
Vec3 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

// pair key with r and f oriented from the smaller id to the larger (f: force on the smaller id)
std::pair<PairKey, PairForce> oriented(const Particles& p, const PairForce& pf) {
  const std::uint32_t ia = p.id[pf.i], ib = p.id[pf.j];
  if (ia < ib) return {{ia, ib}, pf};
  PairForce o = pf;
  o.r_ij = -pf.r_ij;
  o.f_ij = -pf.f_ij;
  return {{ib, ia}, o};
}

std::array<double, 9> virial(const std::vector<PairForce>& pairs) {
  std::array<double, 9> w{};
  for (const PairForce& pf : pairs)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) w[3 * a + b] += pf.r_ij[a] * pf.f_ij[b];
  return w;
}

json initial_state() {
  const Particles init = build_particles();
  json initial = json::array();
  for (std::size_t i = 0; i < init.n_owned; ++i)
    initial.push_back({{"id", init.id[i]}, {"radius", init.radius[i]}, {"material", init.material[i]},
                       {"x", vec(init.x[i])}, {"v", vec(init.v[i])}, {"omega", vec(init.omega[i])}});
  return initial;
}

json snapshot(CohesionModel coh) {
  const Recorded r = run(coh);
  json j;
  j["cohesion"] = name(coh);
  j["steps"] = n_steps;
  j["dt"] = dt;
  json parts = json::array();
  for (const auto& [id, i] : r.index_of_id)
    parts.push_back({{"id", id}, {"x", vec(r.p.x[i])}, {"v", vec(r.p.v[i])}, {"omega", vec(r.p.omega[i])},
                     {"force", vec(r.p.force[i])}, {"torque", vec(r.p.torque[i])}});
  std::map<PairKey, PairForce> sorted;
  for (const PairForce& pf : r.pairs) sorted.insert(oriented(r.p, pf));
  json pairs = json::array();
  for (const auto& [k, pf] : sorted)
    pairs.push_back({{"a", k.a}, {"b", k.b}, {"contact", pf.in_contact}, {"r", vec(pf.r_ij)}, {"f", vec(pf.f_ij)}});
  j["particles"] = parts;
  j["pairs"] = pairs;
  j["virial"] = virial(r.pairs);
  return j;
}

// Objects nest one key per line, arrays of records hold one record per line: readable
// diffs of the reference, and a file a fifth the size of dump(2).
void layout(std::ostream& o, const json& value, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (value.is_object()) {
    o << "{\n";
    std::size_t k = 0;
    for (const auto& [key, item] : value.items()) {
      o << pad << "  " << json(key).dump() << ": ";
      layout(o, item, indent + 2);
      o << (++k < value.size() ? ",\n" : "\n");
    }
    o << pad << "}";
  } else if (value.is_array() && !value.empty() && value.front().is_object()) {
    o << "[\n";
    for (std::size_t i = 0; i < value.size(); ++i)
      o << pad << "  " << value[i].dump() << (i + 1 < value.size() ? ",\n" : "\n");
    o << pad << "]";
  } else {
    o << value.dump();  // numbers: shortest representation that reads back to the same double
  }
}

constexpr CohesionModel all_models[] = {CohesionModel::none, CohesionModel::plain, CohesionModel::modified};

const json& reference() {
  static const json ref = [] {
    const char* regen = std::getenv("CGCM_REGENERATE_FROZEN");
    if (regen && std::string(regen) == "1") {
      json root;
      root["description"] =
          "Frozen DEM forces of tests/dem/frozen_forces_test.cpp (regenerate with CGCM_REGENERATE_FROZEN=1); "
          "the built initial state; per config: the state and forces after the steps (particles by id), "
          "the pairs of the last step (a < b: r = x_a - x_b, f = force on a) and sum r (x) f (row-major)";
      root["initial"] = initial_state();
      for (CohesionModel c : all_models) root["configs"][name(c)] = snapshot(c);
      std::ofstream out(CGCM_FROZEN_FORCES_JSON);
      layout(out, root, 0);
      out << "\n";
      out.close();
      if (!out) throw std::runtime_error("cannot write " + std::string(CGCM_FROZEN_FORCES_JSON));
      std::ifstream back(CGCM_FROZEN_FORCES_JSON);
      if (json::parse(back) != root)  // json == compares the doubles exactly
        throw std::runtime_error(std::string(CGCM_FROZEN_FORCES_JSON) + " does not read back bit for bit");
      std::cout << "[ frozen  ] wrote " << CGCM_FROZEN_FORCES_JSON << "\n";
    }
    std::ifstream in(CGCM_FROZEN_FORCES_JSON);
    if (!in) throw std::runtime_error("cannot read " + std::string(CGCM_FROZEN_FORCES_JSON));
    return json::parse(in);
  }();
  return ref;
}

// Collects mismatches; reports the first few in full and the count.
struct Checker {
  std::string where;
  int failures = 0;
  void component(const std::string& what, double got, double want, double scale) {
    const double tol = 1e-12 * scale;
    if (!(std::fabs(got - want) <= tol)) {
      if (++failures <= 12) {
        std::ostringstream m;
        m.precision(17);
        m << where << ": " << what << " = " << got << ", reference " << want << ", |diff| = "
          << std::fabs(got - want) << " > " << tol;
        ADD_FAILURE() << m.str();
      }
    }
  }
  void vector(const std::string& what, const Vec3& got, const Vec3& want, double scale) {
    static const char* axis[] = {".x", ".y", ".z"};
    for (int d = 0; d < 3; ++d) component(what + axis[d], got[d], want[d], scale);
  }
};

double max_norm(const json& list, const char* field) {
  double m = 0.0;
  for (const json& e : list) m = std::max(m, norm(vec(e.at(field))));
  return m;
}

void compare_with_reference(CohesionModel coh) {
  const json& cfg = reference().at("configs").at(name(coh));
  ASSERT_EQ(cfg.at("steps").get<std::size_t>(), n_steps);
  ASSERT_EQ(cfg.at("dt").get<double>(), dt);

  // 1. The configuration builder: if this fails, the scene changed, not the force code.
  const Particles init = build_particles();
  const json& ref_init = reference().at("initial");
  ASSERT_EQ(init.n_owned, ref_init.size()) << "the configuration builder changed";
  Checker ci{std::string("initial state (") + name(coh) + ")"};
  for (std::size_t i = 0; i < init.n_owned; ++i) {
    const json& e = ref_init[i];
    ASSERT_EQ(init.id[i], e.at("id").get<std::uint32_t>());
    ASSERT_EQ(init.material[i], e.at("material").get<std::uint32_t>()) << "id " << init.id[i];
    const std::string pid = "particle id " + std::to_string(init.id[i]);
    ci.component(pid + " radius", init.radius[i], e.at("radius").get<double>(), r0);
    ci.vector(pid + " x", init.x[i], vec(e.at("x")), box_x);
    ci.vector(pid + " v", init.v[i], vec(e.at("v")), 0.05);
    ci.vector(pid + " omega", init.omega[i], vec(e.at("omega")), 0.05 / r0);
  }
  ASSERT_EQ(ci.failures, 0) << "the configuration builder changed (" << ci.failures
                            << " mismatches): fix it or regenerate, the force comparison would be meaningless";

  // 2. State and forces after the steps, per particle id.
  const Recorded r = run(coh);
  const json& ref_p = cfg.at("particles");
  ASSERT_EQ(r.index_of_id.size(), ref_p.size());
  const double f_scale = max_norm(ref_p, "force"), t_scale = max_norm(ref_p, "torque");
  const double v_scale = max_norm(ref_p, "v"), w_scale = max_norm(ref_p, "omega");
  Checker cp{std::string("after ") + std::to_string(n_steps) + " steps (" + name(coh) + ")"};
  for (const json& e : ref_p) {
    const std::uint32_t id = e.at("id").get<std::uint32_t>();
    const auto it = r.index_of_id.find(id);
    ASSERT_NE(it, r.index_of_id.end()) << "particle id " << id << " missing";
    const std::size_t i = it->second;
    const std::string pid = "particle id " + std::to_string(id);
    cp.vector(pid + " force", r.p.force[i], vec(e.at("force")), f_scale);  // forces of the last step
    cp.vector(pid + " torque", r.p.torque[i], vec(e.at("torque")), t_scale);
    // positions may be wrapped differently (other rebuild times): compare the minimum image
    const Vec3 dx = r.box.minimum_image(r.p.x[i], vec(e.at("x")));
    cp.vector(pid + " x - x_ref (min. image)", dx, Vec3{}, box_x);
    cp.vector(pid + " v", r.p.v[i], vec(e.at("v")), v_scale);
    cp.vector(pid + " omega", r.p.omega[i], vec(e.at("omega")), w_scale);
  }

  // 3. Pair forces of the last step, each at its own scale.
  std::map<PairKey, PairForce> got;
  for (const PairForce& pf : r.pairs) {
    const auto [k, o] = oriented(r.p, pf);
    EXPECT_TRUE(got.emplace(k, o).second) << "pair " << k.a << "-" << k.b << " recorded twice";
  }
  const json& ref_pairs = cfg.at("pairs");
  std::size_t matched = 0;
  for (const json& e : ref_pairs) {
    const PairKey k{e.at("a").get<std::uint32_t>(), e.at("b").get<std::uint32_t>()};
    const std::string pid = "pair " + std::to_string(k.a) + "-" + std::to_string(k.b);
    const auto it = got.find(k);
    if (it == got.end()) {
      ADD_FAILURE() << pid << " is in the reference but was not recorded (" << name(coh) << ")";
      continue;
    }
    ++matched;
    EXPECT_EQ(it->second.in_contact, e.at("contact").get<bool>()) << pid;
    const Vec3 f_ref = vec(e.at("f"));
    cp.vector(pid + " r_ij - r_ref", it->second.r_ij - vec(e.at("r")), Vec3{}, box_x);
    cp.vector(pid + " f_ij", it->second.f_ij, f_ref, norm(f_ref));
  }
  for (const auto& [k, pf] : got)
    if (std::none_of(ref_pairs.begin(), ref_pairs.end(), [&](const json& e) {
          return e.at("a").get<std::uint32_t>() == k.a && e.at("b").get<std::uint32_t>() == k.b;
        }))
      ADD_FAILURE() << "pair " << k.a << "-" << k.b << " recorded but not in the reference (" << name(coh) << ")";
  EXPECT_EQ(matched, ref_pairs.size());

  // 4. Total contact virial sum r (x) f.
  const auto w = virial(r.pairs);
  const json& ref_w = cfg.at("virial");
  double w_scale_max = 0.0;
  for (const json& x : ref_w) w_scale_max = std::max(w_scale_max, std::fabs(x.get<double>()));
  for (int a = 0; a < 9; ++a)
    cp.component("virial[" + std::to_string(a / 3) + "][" + std::to_string(a % 3) + "]", w[a],
                 ref_w.at(a).get<double>(), w_scale_max);

  EXPECT_EQ(cp.failures, 0) << cp.failures << " components differ from " << CGCM_FROZEN_FORCES_JSON
                            << " (only the first 12 are listed)";
}

TEST(FrozenForces, NoCohesion) { compare_with_reference(CohesionModel::none); }
TEST(FrozenForces, PlainVdw) { compare_with_reference(CohesionModel::plain); }
TEST(FrozenForces, ModifiedVdw) { compare_with_reference(CohesionModel::modified); }

// What the configuration covers, so that a change of the builder cannot quietly empty
// the regression (e.g. no contacts left, no cohesion-only pairs, nothing across a face).
TEST(FrozenForces, ConfigurationCoversTheContactCode) {
  {  // initial state, brute force over all pairs (minimum image)
    const Particles p = build_particles();
    const PeriodicBox box = config(CohesionModel::none).box;
    ASSERT_GE(p.n_owned, 32u);
    std::size_t contacts = 0, near_gaps = 0, cohesive_gaps = 0, across = 0;
    double min_overlap = 1.0, max_overlap = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      for (std::size_t j = i + 1; j < p.n_owned; ++j) {
        const Vec3 d = box.minimum_image(p.x[i], p.x[j]);
        const double sum = p.radius[i] + p.radius[j], frac = (sum - norm(d)) / sum;
        if (frac > 0.0) {
          ++contacts;
          min_overlap = std::min(min_overlap, frac);
          max_overlap = std::max(max_overlap, frac);
        } else if (-frac * sum < 1.641e-7) {
          ++near_gaps;
        } else if (frac > -0.25) {
          ++cohesive_gaps;
        }
        if (frac > -0.25 && norm(d - (p.x[i] - p.x[j])) > 0.5 * r0) ++across;
      }
    std::cout << "[ config  ] initial: " << p.n_owned << " particles, " << contacts << " contacts (overlap "
              << 100 * min_overlap << "-" << 100 * max_overlap << " %), " << near_gaps
              << " gaps below s_min^S, " << cohesive_gaps << " gaps in the cohesion range, " << across
              << " interacting pairs across a periodic face\n";
    EXPECT_GE(contacts, 40u);
    EXPECT_GE(near_gaps, 5u);
    EXPECT_GE(cohesive_gaps, 30u);
    EXPECT_GE(across, 20u);
    EXPECT_GE(min_overlap, 0.001 * 0.999);
    EXPECT_LE(max_overlap, 0.02 * 1.001);
  }
  for (CohesionModel coh : all_models) {  // last step
    const Recorded r = run(coh);
    std::size_t contacts = 0, gaps = 0, near_gaps = 0, across = 0, sliding = 0, sticking = 0;
    const MaterialTable mats(config(coh).materials);
    for (const PairForce& pf : r.pairs) {
      (pf.in_contact ? contacts : gaps) += 1;
      if (!pf.in_contact && norm(pf.r_ij) - r.p.radius[pf.i] - r.p.radius[pf.j] < 1.641e-7) ++near_gaps;
      if (norm(pf.r_ij - (r.p.x[pf.i] - r.p.x[pf.j])) > 0.5 * r0) ++across;
      if (coh == CohesionModel::none && pf.in_contact) {  // f = f_n n + f_t exactly
        const Vec3 n = (1.0 / norm(pf.r_ij)) * pf.r_ij;
        const double fn = dot(pf.f_ij, n);
        const double ft = norm(pf.f_ij - fn * n);
        const double mu = mats(r.p.material[pf.i], r.p.material[pf.j]).friction;
        (ft >= (1.0 - 1e-9) * mu * std::fabs(fn) ? sliding : sticking) += 1;
      }
    }
    std::cout << "[ config  ] " << name(coh) << ", step " << n_steps << ": " << r.pairs.size() << " pairs ("
              << contacts << " in contact, " << gaps << " cohesion only, " << near_gaps << " of them below s_min^S), " << across << " across a face, "
              << r.rebuilds << " list builds";
    if (coh == CohesionModel::none) std::cout << ", " << sliding << " sliding / " << sticking << " sticking";
    std::cout << "\n";
    EXPECT_GE(contacts, 30u) << name(coh);
    EXPECT_GE(across, 10u) << name(coh);
    EXPECT_GE(r.rebuilds, 3u) << name(coh);  // the constructor's build plus at least two in the run
    if (coh != CohesionModel::none) {
      EXPECT_GE(gaps, 30u) << name(coh);
      EXPECT_GE(near_gaps, 1u) << name(coh);  // the saturated branch of eq. (2.10) without contact (6 initially)
    }
    if (coh == CohesionModel::none) {
      EXPECT_GE(sliding, 3u);
      EXPECT_GE(sticking, 10u);
    }
  }
}

}  // namespace
}  // namespace cgcm::dem
