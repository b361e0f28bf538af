#pragma once
// Small scene builders shared by the DEM tests (and the benchmark).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::dem::testing {

using cgcm::dem::granular_gas;

inline double kinetic_energy(const Particles& p, bool with_rotation = true) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    e += 0.5 * p.mass[i] * norm2(p.v[i]);
    if (with_rotation) e += 0.5 / p.inv_inertia[i] * norm2(p.omega[i]);
  }
  return e;
}

inline Vec3 momentum(const Particles& p) {
  Vec3 m{};
  for (std::size_t i = 0; i < p.n_owned; ++i) m += p.mass[i] * p.v[i];
  return m;
}

// Granular temperature T = <|v - <v>|^2>/3 (errata #2).
inline double granular_temperature(const Particles& p) {
  Vec3 mean{};
  for (std::size_t i = 0; i < p.n_owned; ++i) mean += p.v[i];
  mean *= 1.0 / static_cast<double>(p.n_owned);
  double s = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) s += norm2(p.v[i] - mean);
  return s / (3.0 * static_cast<double>(p.n_owned));
}

}  // namespace cgcm::dem::testing
