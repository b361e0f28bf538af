#pragma once
// Scene builder: a monodisperse granular gas in a periodic cube (tests, benchmarks, the
// LIGGGHTS comparison deck).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "solver/dem/particles.hpp"
#include "solver/dem/periodic_box.hpp"

namespace cgcm::dem {

// Monodisperse granular gas: N spheres of diameter d at volume fraction phi in a cubic
// periodic box, on a jittered simple-cubic lattice (no initial overlap for phi < 0.5),
// with Gaussian velocities scaled to exactly `v_rms` (3D rms speed, sqrt<|v|^2>) and
// zero total momentum.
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

// Re-draw Gaussian velocities with 3D rms speed v_rms and zero mean (benchmark drive).
inline void redraw_velocities(Particles& p, double v_rms, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 mean{};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.v[i] = {g(rng), g(rng), g(rng)};
    mean += p.v[i];
  }
  mean *= 1.0 / static_cast<double>(p.n_owned);
  double s2 = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.v[i] -= mean;
    s2 += norm2(p.v[i]);
  }
  const double scale = v_rms / std::sqrt(s2 / static_cast<double>(p.n_owned));
  for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] *= scale;
}

}  // namespace cgcm::dem
