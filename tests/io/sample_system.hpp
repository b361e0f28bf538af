#pragma once
// A small, dense, frictional DEM system for the I/O tests: 4^3 spheres on a jittered
// lattice slightly closer than a diameter in a periodic box, so contacts (also across
// the periodic faces, through ghosts) and tangential history exist from the first steps.
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "solver/dem/system.hpp"
#include "solver/io/snapshot.hpp"

namespace cgcm::io::testing {

inline constexpr double sample_d = 75e-6;

inline dem::SystemConfig sample_config(std::size_t n_side = 4) {
  dem::SystemConfig c;
  const double a = 0.995 * sample_d;
  const double l = a * static_cast<double>(n_side);
  c.box.length = {l, l, l};
  c.materials = {dem::Material{1e6, 0.42, 0.9, 0.5, 1500.0}, dem::Material{2e6, 0.3, 0.8, 0.3, 2500.0}};
  c.effects = {true, true, dem::CohesionModel::none};
  c.gravity = {0.0, 0.0, -9.81};
  c.max_impact_speed = 0.5;
  return c;
}

inline dem::Particles sample_particles(std::size_t n_side = 4, std::uint64_t seed = 7) {
  const double a = 0.995 * sample_d;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dem::Particles p;
  std::uint32_t k = 0;
  for (std::size_t iz = 0; iz < n_side; ++iz)
    for (std::size_t iy = 0; iy < n_side; ++iy)
      for (std::size_t ix = 0; ix < n_side; ++ix) {
        const cgcm::Vec3 x{(static_cast<double>(ix) + 0.5) * a + 0.002 * sample_d * u(rng),
                          (static_cast<double>(iy) + 0.5) * a + 0.002 * sample_d * u(rng),
                          (static_cast<double>(iz) + 0.5) * a + 0.002 * sample_d * u(rng)};
        const cgcm::Vec3 v{0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)};
        const cgcm::Vec3 w{1e3 * u(rng), 1e3 * u(rng), 1e3 * u(rng)};
        const std::uint32_t mat = k % 3 == 0 ? 1u : 0u;
        const double rho = mat == 1 ? 2500.0 : 1500.0;
        // ids deliberately not 0..n-1 in storage order: 1000 + 7k mod a prime
        const std::uint32_t id = 1000u + (7u * k) % 101u;
        p.add(x, v, 0.5 * sample_d * (1.0 + 0.001 * u(rng)), rho, mat, id, w);
        ++k;
      }
  return p;
}

// The system after `steps` recorded steps (pairs of the last one in `pairs`).
inline dem::System sample_system(std::vector<dem::PairForce>& pairs, std::size_t steps = 40) {
  dem::System s(sample_config(), sample_particles());
  for (std::size_t k = 0; k < steps; ++k) s.step_and_record(pairs);
  return s;
}

// Gas fields on a small anisotropic grid with a non-zero origin (a scalar and a vector field).
inline GasFields sample_gas() {
  GasFields g;
  g.grid.n = {3, 2, 4};
  g.grid.origin = {0.0, -1e-4, 2e-4};
  g.grid.spacing = {1e-4, 2e-4, 3e-4};
  const std::size_t nc = g.grid.n_cells();
  CellField phi{"phi", "1", 1, std::vector<double>(nc)};
  CellField ug{"u_g", "m/s", 3, std::vector<double>(3 * nc)};
  std::iota(phi.values.begin(), phi.values.end(), 0.25);
  for (std::size_t k = 0; k < ug.values.size(); ++k) ug.values[k] = -0.1 * static_cast<double>(k) + 1e-17;
  g.fields = {phi, ug};
  return g;
}

}  // namespace cgcm::io::testing
