#include "reproduce/accuracy/skin.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/timer.hpp"
#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

using namespace cgcm::dem;

namespace {

System make(GasSpec spec, double skin_fraction) {
  spec.skin_fraction = skin_fraction;
  return make_gas(spec);
}

std::uint64_t key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

// Brute-force reference: id pairs with centre distance < r_i + r_k + extra (minimum image).
std::vector<std::uint64_t> brute_force_pairs(const System& s, double extra) {
  const Particles& p = s.particles();
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::size_t k = i + 1; k < p.n_owned; ++k) {
      const double range = p.radius[i] + p.radius[k] + extra;
      if (norm2(s.box().minimum_image(p.x[i], p.x[k])) < range * range) out.push_back(key(p.id[i], p.id[k]));
    }
  return out;
}

std::unordered_set<std::uint64_t> listed_pairs(const System& s) {
  const Particles& p = s.particles();
  const auto& first = s.neighbours().first();
  const auto& partner = s.neighbours().partner();
  std::unordered_set<std::uint64_t> out;
  out.reserve(partner.size() * 2);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t q = first[i]; q < first[i + 1]; ++q) out.insert(key(p.id[i], p.id[partner[q]]));
  return out;
}

}  // namespace

double skin_wall(const GasSpec& gas, double skin_fraction, std::size_t steps) {
  System s = make(gas, skin_fraction);
  const Stopwatch clock;
  s.run(steps);
  return clock.seconds();
}

SkinResult skin_check(const GasSpec& gas, double skin_fraction, std::size_t steps, std::size_t timed_steps,
                      int timing_repeats, int frozen_starts) {
  SkinResult out;
  out.skin_fraction = skin_fraction;
  for (int rep = 0; rep < timing_repeats; ++rep) {  // timed runs without checks
    const double w = skin_wall(gas, skin_fraction, timed_steps);
    out.wall_s = rep == 0 ? w : std::min(out.wall_s, w);
  }
  System s = make(gas, skin_fraction);
  const std::uint64_t rebuilds0 = s.rebuilds();
  double listed = 0;
  for (std::size_t n = 0; n < steps; ++n) {
    s.step();
    const auto list = listed_pairs(s);
    listed += static_cast<double>(list.size());
    for (std::uint64_t k : brute_force_pairs(s, 0.0)) {
      out.contact_pair_steps += 1;
      if (!list.contains(k)) out.missed_pair_steps += 1;
    }
  }
  out.rebuilds = static_cast<double>(s.rebuilds() - rebuilds0);
  out.steps_per_rebuild = static_cast<double>(steps) / std::max(1.0, out.rebuilds);
  out.listed_pairs_per_particle = listed / static_cast<double>(steps) / static_cast<double>(s.particles().n_owned);
  // frozen lists: built by brute force with the same skin at `frozen_starts` instants
  const double skin = skin_fraction * diameter;
  double sum = 0, mn = 1e300;
  for (int start = 0; start < frozen_starts; ++start) {
    const auto frozen_v = brute_force_pairs(s, skin);
    const std::unordered_set<std::uint64_t> frozen(frozen_v.begin(), frozen_v.end());
    std::size_t m = 0;
    bool missed = false;
    while (!missed && m < 20000) {
      s.step();
      ++m;
      for (std::uint64_t k : brute_force_pairs(s, 0.0))
        if (!frozen.contains(k)) {
          missed = true;
          break;
        }
    }
    sum += static_cast<double>(m);
    mn = std::min(mn, static_cast<double>(m));
  }
  out.frozen_steps_min = mn;
  out.frozen_steps_mean = sum / frozen_starts;
  return out;
}

}  // namespace cgcm::accuracy
