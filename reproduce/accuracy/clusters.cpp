#include "reproduce/accuracy/clusters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "reproduce/accuracy/capture.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/gas.hpp"
#include "reproduce/accuracy/timer.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/granular_gas.hpp"

namespace cgcm::accuracy {

using namespace cgcm::dem;

namespace {


std::size_t find(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

struct Snapshot {
  double coordination, mean, weight_mean, largest, singlets;
  std::vector<double> histogram;
};

// Connected components of the contact graph (pairs with overlap) by union-find.
Snapshot analyse(const Particles& p, const std::vector<PairForce>& pairs) {
  const std::size_t n = p.n_owned;
  std::vector<std::size_t> parent(n), contacts(n, 0);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const PairForce& f : pairs) {
    if (!f.in_contact) continue;
    ++contacts[f.i];
    ++contacts[f.j];
    parent[find(parent, f.i)] = find(parent, f.j);
  }
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[find(parent, i)];
  Snapshot s{};
  s.histogram.assign(n + 1, 0.0);
  double clusters = 0, sum2 = 0;
  for (std::size_t c : size)
    if (c > 0) {
      clusters += 1;
      sum2 += static_cast<double>(c * c);
      s.largest = std::max(s.largest, static_cast<double>(c));
      s.histogram[c] += static_cast<double>(c);
    }
  s.mean = static_cast<double>(n) / clusters;
  s.weight_mean = sum2 / static_cast<double>(n);
  s.coordination = std::accumulate(contacts.begin(), contacts.end(), 0.0) / static_cast<double>(n);
  s.singlets = static_cast<double>(std::count(contacts.begin(), contacts.end(), std::size_t{0})) / static_cast<double>(n);
  return s;
}

}  // namespace

ClusterResult cohesive_gas(const ClusterGasSpec& spec) {
  PeriodicBox box;
  Particles p = granular_gas(spec.n_side, diameter, spec.phi, density, spec.v_rms, spec.seed, box);
  {  // rotational temperature equal to the translational one (I w^2 = m v^2 per axis)
    std::mt19937_64 rng(spec.seed + 1000);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double sw = spec.v_rms / std::sqrt(3.0) * std::sqrt(p.mass[i] * p.inv_inertia[i]);
      p.omega[i] = {sw * g(rng), sw * g(rng), sw * g(rng)};
    }
  }
  SystemConfig c;
  c.box = box;
  c.materials = {Material{spec.youngs, poisson, 0.9, 0.5, density}};
  c.effects = {true, true, spec.model};
  if (spec.model == CohesionModel::plain) c.plain_vdw = {spec.hamaker, s_min_real};
  if (spec.model == CohesionModel::modified) c.modified_vdw = modified_params(spec.youngs, spec.hamaker);
  const double v_dt = std::max(3 * spec.v_rms, 2 * energy_balance_capture_speed(spec.hamaker, 0.9));
  c.max_impact_speed = v_dt;
  c.dt = pair_contact_time(spec.youngs, v_dt) / spec.k;
  c.allow_dt_above_limit = true;
  System s(c, std::move(p));
  const double t0 = granular_temperature(s.particles());
  const double t_free = std::sqrt(std::numbers::pi) * diameter / (24.0 * spec.phi * g0_eq_3_6(spec.phi) * std::sqrt(t0));
  const auto steps = static_cast<std::size_t>(spec.free_times * t_free / s.dt());
  const std::size_t window = steps - steps / 5, every = std::max<std::size_t>(1, steps / 100);
  std::vector<PairForce> pairs;
  ClusterResult out;
  int samples = 0;
  const Stopwatch clock;
  for (std::size_t n = 0; n < steps; ++n) {
    if (n < window || (n % every != 0 && n + 1 != steps)) {
      s.step();
      continue;
    }
    s.step_and_record(pairs);
    const Snapshot snap = analyse(s.particles(), pairs);
    out.coordination += snap.coordination;
    out.mean_cluster += snap.mean;
    out.weight_mean_cluster += snap.weight_mean;
    out.largest_cluster += snap.largest;
    out.singlet_fraction += snap.singlets;
    ++samples;
    if (n + 1 == steps) out.size_histogram = snap.histogram;
  }
  out.wall_s = clock.seconds();
  out.coordination /= samples;
  out.mean_cluster /= samples;
  out.weight_mean_cluster /= samples;
  out.largest_cluster /= samples;
  out.singlet_fraction /= samples;
  out.t_over_t0 = granular_temperature(s.particles()) / t0;
  out.dt = s.dt();
  out.sim_time = s.time();
  out.steps = static_cast<double>(s.steps());
  return out;
}

}  // namespace cgcm::accuracy
