#include "reproduce/accuracy/gas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "closures/kinetic_theory.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/timer.hpp"
#include "solver/dem/granular_gas.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

using namespace cgcm::dem;

double g0_eq_3_6(double phi) { return closures::radial_distribution(phi, closures::Parameters{}); }

System make_gas(const GasSpec& spec) {
  PeriodicBox box;
  Particles p = granular_gas(spec.n_side, diameter, spec.phi, density, spec.v_rms, spec.seed, box);
  SystemConfig c;
  c.box = box;
  c.materials = {Material{spec.youngs, poisson, spec.restitution, 0.0, density}};
  c.effects = {false, false, CohesionModel::none};
  c.max_impact_speed = 3.0 * spec.v_rms;
  c.dt = pair_contact_time(spec.youngs, c.max_impact_speed) / spec.k;
  c.allow_dt_above_limit = true;  // the sweep sets dt relative to t_c, possibly above the engine's limit
  c.skin_fraction = spec.skin_fraction;
  return System(c, std::move(p));
}

namespace {

// Hertz elastic energy of the recorded contacts, U = (8/15) Y* sqrt(r*) delta^{5/2}.
double elastic_energy(const Particles& p, const std::vector<PairForce>& pairs, double youngs) {
  const double y_eff = youngs / (2.0 * (1.0 - poisson * poisson));
  double u = 0;
  for (const PairForce& f : pairs) {
    if (!f.in_contact) continue;
    const double ri = p.radius[f.i], rj = p.radius[f.j];
    const double delta = ri + rj - norm(f.r_ij);
    if (delta > 0) u += 8.0 / 15.0 * y_eff * std::sqrt(ri * rj / (ri + rj)) * std::pow(delta, 2.5);
  }
  return u;
}

double free_time(double phi, double t) {
  return std::sqrt(std::numbers::pi) * diameter / (24.0 * phi * g0_eq_3_6(phi) * std::sqrt(t));
}

}  // namespace

ElasticResult elastic_drift(const GasSpec& spec, double free_times) {
  GasSpec g = spec;
  g.restitution = 1.0;
  System s = make_gas(g);
  std::vector<PairForce> pairs;
  const Stopwatch clock;
  const double t0 = granular_temperature(s.particles());
  const double t_run = free_times * free_time(g.phi, t0);
  const auto steps = static_cast<std::size_t>(t_run / s.dt());
  s.step_and_record(pairs);
  const double e0 = kinetic_energy(s.particles(), false) + elastic_energy(s.particles(), pairs, g.youngs);
  ElasticResult out;
  const std::size_t every = std::max<std::size_t>(1, steps / 200);
  for (std::size_t n = 1; n < steps; ++n) {
    if (n % every != 0 && n + 1 != steps) {
      s.step();
      continue;
    }
    s.step_and_record(pairs);
    const double e = kinetic_energy(s.particles(), false) + elastic_energy(s.particles(), pairs, g.youngs);
    out.max_drift = std::max(out.max_drift, std::fabs(e - e0) / e0);
    out.final_drift = (e - e0) / e0;
  }
  out.wall_s = clock.seconds();
  // each free time is one collision per particle
  out.collisions_per_particle = free_times;
  out.dt = s.dt();
  out.sim_time = s.time();
  out.steps = static_cast<double>(s.steps());
  return out;
}

CoolingResult haff_cooling(const GasSpec& spec, double t_end_ratio, double transient) {
  System s = make_gas(spec);
  const double e = spec.restitution, phi = spec.phi, g0 = g0_eq_3_6(phi);
  const double k_haff = 8 * phi * g0 * (1 - e * e) / (std::sqrt(std::numbers::pi) * diameter);
  const double t0 = granular_temperature(s.particles());
  const double t_run = (1 / std::sqrt(t_end_ratio) - 1) / std::sqrt(t0) * 2 / k_haff;
  const auto steps = static_cast<std::size_t>(t_run / s.dt());
  const auto skip = static_cast<std::size_t>(transient * static_cast<double>(steps));
  const std::size_t every = std::max<std::size_t>(1, steps / 400);
  const double volume = s.box().volume();
  std::vector<PairForce> pairs;
  std::vector<double> ts, ys;
  double z_sum = 0, contacts = 0, t_fit0 = 0;
  int z_n = 0;
  // wall time of the plain steps only (the sampling steps also record pairs and measure),
  // scaled to all steps: the cost of the simulation, not of this diagnostic
  double wall_steps = 0;
  std::size_t plain_steps = 0;
  for (std::size_t n = 0; n < steps; ++n) {
    if (n < skip || n % every != 0) {
      const Stopwatch clock;
      s.step();
      wall_steps += clock.seconds();
      ++plain_steps;
      continue;
    }
    s.step_and_record(pairs);
    const Particles& p = s.particles();
    const double t = granular_temperature(p);
    double virial = 0;
    int in_contact = 0;
    for (const PairForce& f : pairs) {
      virial += dot(f.r_ij, f.f_ij);
      in_contact += f.in_contact ? 1 : 0;
    }
    const double kin = 3.0 * static_cast<double>(p.n_owned) * p.mass[0] * t;  // sum m |v - <v>|^2
    const double pressure = (kin + virial) / (3.0 * volume);
    z_sum += pressure / (density * phi * t);
    contacts += 2.0 * in_contact / static_cast<double>(p.n_owned);
    ++z_n;
    if (ts.empty()) t_fit0 = t;
    ts.push_back(s.time());
    ys.push_back(1 / std::sqrt(t));
  }
  CoolingResult out;
  out.wall_s = wall_steps * static_cast<double>(steps) / static_cast<double>(std::max<std::size_t>(1, plain_steps));
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    mt += ts[i];
    my += ys[i];
  }
  mt /= static_cast<double>(ts.size());
  my /= static_cast<double>(ts.size());
  double sty = 0, stt = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    sty += (ts[i] - mt) * (ys[i] - my);
    stt += (ts[i] - mt) * (ts[i] - mt);
  }
  out.slope_ratio = sty / stt / (0.5 * k_haff);
  out.z_measured = z_sum / z_n;
  out.z_kinetic = 1 + 2 * (1 + e) * phi * g0;
  out.contact_fraction = contacts / z_n;
  out.t_end_over_t0 = granular_temperature(s.particles()) / t_fit0;
  out.dt = s.dt();
  out.sim_time = s.time();
  out.steps = static_cast<double>(s.steps());
  return out;
}

CoolingMean haff_cooling_mean(const GasSpec& spec, double t_end_ratio, int n_seeds) {
  CoolingMean m;
  double sq = 0;
  for (int i = 0; i < n_seeds; ++i) {
    GasSpec g = spec;
    g.seed = spec.seed + static_cast<unsigned>(i);
    const CoolingResult c = haff_cooling(g, t_end_ratio);
    m.mean.slope_ratio += c.slope_ratio / n_seeds;
    sq += c.slope_ratio * c.slope_ratio;
    m.mean.z_measured += c.z_measured / n_seeds;
    m.mean.z_kinetic = c.z_kinetic;
    m.mean.contact_fraction += c.contact_fraction / n_seeds;
    m.mean.t_end_over_t0 += c.t_end_over_t0 / n_seeds;
    m.mean.dt = c.dt;
    m.mean.sim_time += c.sim_time;
    m.mean.wall_s += c.wall_s;
    m.mean.steps += c.steps;
  }
  if (n_seeds > 1) {
    const double var = (sq - n_seeds * m.mean.slope_ratio * m.mean.slope_ratio) / (n_seeds - 1);
    m.slope_ratio_sem = std::sqrt(std::max(0.0, var) / n_seeds);
  }
  return m;
}

}  // namespace cgcm::accuracy
