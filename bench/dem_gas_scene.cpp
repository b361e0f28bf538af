// The LIGGGHTS comparison scene (bench/liggghts/gas.in) run by cgcm, as a plain program so
// that bench/liggghts/compare.py can alternate the two codes run by run.
//   dem_gas_scene <n_side> <phi> <dt> <skin [m]> <blocks of 250 steps>
// Simple-cubic start, velocities uniform per component with 3D rms 0.2 m/s, re-drawn
// before every timed block; prints the timed loop as "Loop time of <s> ..." like LIGGGHTS.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "solver/dem/system.hpp"

using namespace cgcm::dem;

namespace {
void uniform_velocities(Particles& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] = {u(rng), u(rng), u(rng)};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s n_side phi dt skin blocks\n", argv[0]);
    return 2;
  }
  const std::size_t ns = std::strtoul(argv[1], nullptr, 10);
  const double phi = std::atof(argv[2]), dt = std::atof(argv[3]), skin = std::atof(argv[4]);
  const int blocks = std::atoi(argv[5]);
  const double d = 75e-6, rho = 1500.0;
  const double a = d * std::cbrt(std::numbers::pi / (6 * phi));
  SystemConfig c;
  c.box.length = {a * static_cast<double>(ns), a * static_cast<double>(ns), a * static_cast<double>(ns)};
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, rho}};
  c.effects = {true, true, CohesionModel::none};
  c.max_impact_speed = 1.0;
  c.dt = dt;
  c.skin_fraction = skin / d;
  Particles p;
  std::uint32_t id = 0;
  for (std::size_t z = 0; z < ns; ++z)
    for (std::size_t y = 0; y < ns; ++y)
      for (std::size_t x = 0; x < ns; ++x)
        p.add({(static_cast<double>(x) + 0.5) * a, (static_cast<double>(y) + 0.5) * a, (static_cast<double>(z) + 0.5) * a},
              {}, 0.5 * d, rho, 0, id++);
  std::mt19937_64 rng(2024);
  uniform_velocities(p, rng);
  System s(c, std::move(p));
  s.run(200);
  double loop = 0.0;
  for (int b = 0; b < blocks; ++b) {
    uniform_velocities(s.particles(), rng);
    const auto t0 = std::chrono::steady_clock::now();
    s.run(250);
    loop += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double n = static_cast<double>(s.particles().n_owned);
  std::printf("Loop time of %.6f on 1 procs for %d steps with %zu atoms\n", loop, 250 * blocks, s.particles().n_owned);
  std::printf("particle-steps/s %.4e  pairs/atom %.3f  rebuild every %.1f steps\n", n * 250 * blocks / loop,
              static_cast<double>(s.neighbours().n_pairs()) / n, static_cast<double>(s.steps()) / static_cast<double>(s.rebuilds()));
  return 0;
}
