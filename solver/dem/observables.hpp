#pragma once
// Whole-system observables of the owned particles (ghost images excluded): what run
// summaries, validation tests and sweeps measure.
#include "solver/dem/particles.hpp"

namespace cgcm::dem {

// sum m v^2 / 2 (+ sum I omega^2 / 2 with rotation) [J]
[[nodiscard]] inline double kinetic_energy(const Particles& p, bool with_rotation = true) noexcept {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    e += 0.5 * p.mass[i] * norm2(p.v[i]);
    if (with_rotation) e += 0.5 / p.inv_inertia[i] * norm2(p.omega[i]);
  }
  return e;
}

// sum m v [kg m/s]
[[nodiscard]] inline Vec3 momentum(const Particles& p) noexcept {
  Vec3 m{};
  for (std::size_t i = 0; i < p.n_owned; ++i) m += p.mass[i] * p.v[i];
  return m;
}

// sum m [kg]
[[nodiscard]] inline double total_mass(const Particles& p) noexcept {
  double m = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) m += p.mass[i];
  return m;
}

// Granular temperature of the whole system, T = <|v - <v>|^2> / 3 (eq. 2.16 with the 1/N
// of errata #2; unweighted mean, as for the monodisperse systems it is used on) [m^2/s^2].
[[nodiscard]] inline double granular_temperature(const Particles& p) noexcept {
  Vec3 mean{};
  for (std::size_t i = 0; i < p.n_owned; ++i) mean += p.v[i];
  mean *= 1.0 / static_cast<double>(p.n_owned);
  double s = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) s += norm2(p.v[i] - mean);
  return s / (3.0 * static_cast<double>(p.n_owned));
}

}  // namespace cgcm::dem
