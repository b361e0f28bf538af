// Gas phase (issue 4) benchmarks: one gas step per cell at 16^3 .. 64^3 cells (the
// pressure solve's cost vs N), the particle -> grid mapping and grid -> particle forces
// per particle. Suspension: Table 1 particles (d = 75 um) at <phi> = 0.1, cells of 3 d.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>
#include <random>
#include <vector>

#include "solver/coupling/two_way_coupling.hpp"
#include "solver/gas/gas_solver.hpp"

namespace {

using namespace cgcm::gas;
using namespace cgcm::coupling;
using cgcm::Vec3;

constexpr double kD = 75e-6;

struct Suspension {
  std::vector<Vec3> x, v, f;
  std::vector<double> r, m;
  ParticleView view() const { return {x, v, r, m}; }
};

Suspension random_suspension(const Grid& g, double phi, unsigned seed) {
  const double vp = std::numbers::pi * kD * kD * kD / 6.0;
  const auto n = static_cast<std::size_t>(phi * g.volume() / vp);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), uv(-0.3, 0.3);
  Suspension s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back({u(rng) * g.length(0), u(rng) * g.length(1), u(rng) * g.length(2)});
    s.v.push_back({uv(rng), uv(rng), uv(rng)});
    s.f.push_back({});
    s.r.push_back(0.5 * kD);
    s.m.push_back(1500.0 * vp);
  }
  // cell order, as the DEM keeps its particles (System sorts them at every rebuild)
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto cell = [&](std::size_t i) {
    const auto c = [&](int d) { return static_cast<int>(s.x[i][static_cast<std::size_t>(d)] / g.h()) % g.n(d); };
    return g.index(c(0), c(1), c(2));
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cell(a) < cell(b); });
  Suspension t;
  for (std::size_t i : order) {
    t.x.push_back(s.x[i]);
    t.v.push_back(s.v[i]);
    t.f.push_back({});
    t.r.push_back(s.r[i]);
    t.m.push_back(s.m[i]);
  }
  return t;
}

GasParams params() {
  GasParams p;
  p.gravity = {0.0, 0.0, -9.81};
  p.pressure.rtol = 1e-8;
  return p;
}

// One gas step (momentum predictor, variable-coefficient pressure solve, correction)
// alternating between the coupling fields of two particle configurations dt apart, so every
// step carries a continuity source d eps/dt and a fresh pressure problem.
void BM_GasStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Grid g(n, n, n, 3 * kD);
  Suspension s = random_suspension(g, 0.1, 1);
  const double dt = 5e-5;
  GasSolver gas(g, params());
  TwoWayCoupling a(g), b(g);
  a.initialize(s.view(), gas);
  for (std::size_t i = 0; i < s.x.size(); ++i)
    for (std::size_t d = 0; d < 3; ++d) s.x[i][d] += dt * s.v[i][d];
  b.map(s.view(), gas);
  for (int k = 0; k < 4; ++k) gas.step(dt, k % 2 ? &a.fields() : &b.fields());  // past the start-up
  std::size_t iters = 0, steps = 0;
  for (auto _ : state) {
    const GasStepStats st = gas.step(dt, steps % 2 ? &a.fields() : &b.fields());
    iters += static_cast<std::size_t>(st.pressure.iterations);
    ++steps;
  }
  state.counters["cells"] = static_cast<double>(g.cells());
  state.counters["cg_iters"] = static_cast<double>(iters) / static_cast<double>(steps);
  state.counters["s_per_cell"] = benchmark::Counter(static_cast<double>(g.cells()) * static_cast<double>(steps),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GasStep)->Arg(16)->Arg(32)->Arg(48)->Arg(64)->Unit(benchmark::kMillisecond);

// Particle -> grid (phi on 4 MAC locations, eps and slip at the particle, drag law, K and S).
void BM_Mapping(benchmark::State& state) {
  const Grid g(24, 24, 24, 3 * kD);
  const Suspension s = random_suspension(g, static_cast<double>(state.range(0)) / 100.0, 2);
  GasSolver gas(g, params());
  TwoWayCoupling cp(g);
  for (auto _ : state) {
    cp.map(s.view(), gas);
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = static_cast<double>(s.x.size());
  state.counters["s_per_particle"] = benchmark::Counter(static_cast<double>(s.x.size()) * static_cast<double>(state.iterations()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Mapping)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

// Grid -> particle: f_{g->p} = -V_p grad p_g + f_d at every particle.
void BM_ParticleForces(benchmark::State& state) {
  const Grid g(24, 24, 24, 3 * kD);
  Suspension s = random_suspension(g, static_cast<double>(state.range(0)) / 100.0, 3);
  GasSolver gas(g, params());
  TwoWayCoupling cp(g);
  cp.initialize(s.view(), gas);
  cp.step(s.view(), gas, 5e-5, s.f);
  for (auto _ : state) {
    cp.particle_forces(gas, s.f);
    benchmark::ClobberMemory();
  }
  state.counters["s_per_particle"] = benchmark::Counter(static_cast<double>(s.x.size()) * static_cast<double>(state.iterations()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParticleForces)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
