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

double e_eff_eq_3_16(double e_p, double mu_p) {
  closures::Parameters p;
  p.e_p = e_p;
  p.mu_p = mu_p;
  return closures::effective_restitution(p);
}

double haff_rate(double phi, double g0, double e, double d) {
  return 8 * phi * g0 * (1 - e * e) / (std::sqrt(std::numbers::pi) * d);
}

double haff_time(double k_haff, double t0, double t_end_ratio) {
  return (1 / std::sqrt(t_end_ratio) - 1) / std::sqrt(t0) * 2 / k_haff;
}

double least_squares_slope(const std::vector<double>& t, const std::vector<double>& y) {
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    mt += t[i];
    my += y[i];
  }
  mt /= static_cast<double>(t.size());
  my /= static_cast<double>(t.size());
  double sty = 0, stt = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    sty += (t[i] - mt) * (y[i] - my);
    stt += (t[i] - mt) * (t[i] - mt);
  }
  return sty / stt;
}

System make_gas(const GasSpec& spec) {
  PeriodicBox box;
  Particles p = granular_gas(spec.n_side, diameter, spec.phi, density, spec.v_rms, spec.seed, box);
  const bool friction = spec.mu_p > 0.0;
  if (friction)  // I w^2 = m v^2 per axis, v_axis = v_rms / sqrt(3)
    spin_at_equipartition(p, spec.spin_seed, [&](std::size_t i) {
      return spec.v_rms / std::sqrt(3.0) * std::sqrt(p.mass[i] * p.inv_inertia[i]);
    });
  SystemConfig c;
  c.box = box;
  c.materials = {Material{spec.youngs, poisson, spec.restitution, spec.mu_p, density}};
  c.effects = {friction, friction, CohesionModel::none};
  c.max_impact_speed = 3.0 * spec.v_rms;
  // t_c / k at 3 v_rms (the Rayleigh limit is meant for dense packings)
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

namespace {

// What the sampling steps of a Haff cooling run collect.
struct CoolingSamples {
  std::vector<double> ts, ys;  // t and 1/sqrt(T)
  double t_fit0 = 0;           // T at the first sample
  double z_sum = 0, contacts = 0;
  int z_n = 0;
};

// One sampling step: advances s recording the pairs, then T, 1/sqrt(T), Z = p / (rho_s phi T)
// with p = (kin + virial) / 3V and the contacts per particle.
void sample_step(System& s, double phi, std::vector<PairForce>& pairs, CoolingSamples& c) {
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
  const double pressure = (kin + virial) / (3.0 * s.box().volume());
  c.z_sum += pressure / (density * phi * t);
  c.contacts += 2.0 * in_contact / static_cast<double>(p.n_owned);
  ++c.z_n;
  if (c.ts.empty()) c.t_fit0 = t;
  c.ts.push_back(s.time());
  c.ys.push_back(1 / std::sqrt(t));
}

}  // namespace

CoolingResult haff_cooling(const GasSpec& spec, double t_end_ratio, double transient) {
  System s = make_gas(spec);
  const double e = spec.restitution, phi = spec.phi, g0 = g0_eq_3_6(phi);
  const double k_haff = haff_rate(phi, g0, e_eff_eq_3_16(e, spec.mu_p), diameter);
  const double t_run = haff_time(k_haff, granular_temperature(s.particles()), t_end_ratio);
  const auto steps = static_cast<std::size_t>(t_run / s.dt());
  const auto skip = static_cast<std::size_t>(transient * static_cast<double>(steps));
  const std::size_t every = spec.sample_every > 0 ? spec.sample_every : std::max<std::size_t>(1, steps / 400);
  std::vector<PairForce> pairs;
  CoolingSamples c;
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
    sample_step(s, phi, pairs, c);
  }
  CoolingResult out;
  out.wall_s = wall_steps * static_cast<double>(steps) / static_cast<double>(std::max<std::size_t>(1, plain_steps));
  out.slope = least_squares_slope(c.ts, c.ys);
  out.slope_haff = 0.5 * k_haff;
  out.slope_ratio = out.slope / out.slope_haff;
  out.z_measured = c.z_sum / c.z_n;
  out.z_kinetic = 1 + 2 * (1 + e) * phi * g0;
  out.contact_fraction = c.contacts / c.z_n;
  out.t_end_over_t0 = granular_temperature(s.particles()) / c.t_fit0;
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
