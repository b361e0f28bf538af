#pragma once
// Shared set-ups for the coupling tests: a particle cloud in the gas's own layout and the
// tests' simple explicit particle update (collisions off).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "solver/coupling/particle_view.hpp"
#include "tests/gas/table1_gas.hpp"

namespace cgcm::coupling::test {

using gas::test::kMuG, gas::test::kRhoG;

// Table 1 material and gas.
inline constexpr double kD = 75e-6, kRhoP = 1500.0;

struct Cloud {
  std::vector<Vec3> x, v, f;
  std::vector<double> r, m;

  void add(const Vec3& pos, const Vec3& vel, double d = kD, double rho_p = kRhoP) {
    x.push_back(pos);
    v.push_back(vel);
    f.push_back({});
    r.push_back(0.5 * d);
    m.push_back(rho_p * std::numbers::pi * d * d * d / 6.0);
  }
  [[nodiscard]] ParticleView view() const { return ParticleView{x, v, r, m}; }
  [[nodiscard]] std::size_t size() const { return x.size(); }
  // Explicit Euler with the coupling force held over dt: v += dt (f/m + g), x += dt v.
  void advance(double dt, const Vec3& g) {
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t d = 0; d < 3; ++d) {
        v[i][d] += dt * (f[i][d] / m[i] + g[d]);
        x[i][d] += dt * v[i][d];
      }
  }
  [[nodiscard]] Vec3 momentum() const {
    Vec3 p{};
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t d = 0; d < 3; ++d) p[d] += m[i] * v[i][d];
    return p;
  }
};

inline Cloud random_cloud(std::size_t n, const Vec3& box, double v_scale, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), um(-1.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i)
    c.add({u01(rng) * box[0], u01(rng) * box[1], u01(rng) * box[2]}, {v_scale * um(rng), v_scale * um(rng), v_scale * um(rng)});
  return c;
}

}  // namespace cgcm::coupling::test
