#pragma once
// Small scene builders shared by the DEM tests (and the benchmark).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "solver/dem/system.hpp"

namespace cgcm::dem::testing {

// Monodisperse granular gas: N spheres of diameter d at volume fraction phi in a cubic
// periodic box, on a jittered simple-cubic lattice (no initial overlap for phi < 0.5),
// with Gaussian velocities of the given rms per component... scaled to exactly
// `v_rms` (3D rms speed) and zero total momentum.
inline Particles granular_gas(std::size_t n_side, double d, double phi, double density, double v_rms,
                              std::uint64_t seed, PeriodicBox& box) {
  const std::size_t n = n_side * n_side * n_side;
  const double vp = std::numbers::pi / 6.0 * d * d * d;
  const double l = std::cbrt(static_cast<double>(n) * vp / phi);
  box.length = {l, l, l};
  const double a = l / static_cast<double>(n_side);
  const double jitter = std::max(0.0, 0.5 * (a - d) * 0.98);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Particles p;
  std::vector<Vec3> vel(n);
  Vec3 mean{};
  for (auto& v : vel) {
    v = {g(rng), g(rng), g(rng)};
    mean += v;
  }
  mean *= 1.0 / static_cast<double>(n);
  double s2 = 0.0;
  for (auto& v : vel) {
    v -= mean;
    s2 += norm2(v);
  }
  const double scale = v_rms / std::sqrt(s2 / static_cast<double>(n));
  std::uint32_t id = 0;
  for (std::size_t iz = 0; iz < n_side; ++iz)
    for (std::size_t iy = 0; iy < n_side; ++iy)
      for (std::size_t ix = 0; ix < n_side; ++ix) {
        const Vec3 c{(static_cast<double>(ix) + 0.5) * a + jitter * u(rng),
                     (static_cast<double>(iy) + 0.5) * a + jitter * u(rng),
                     (static_cast<double>(iz) + 0.5) * a + jitter * u(rng)};
        p.add(c, scale * vel[id], 0.5 * d, density, 0, id);
        ++id;
      }
  return p;
}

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
