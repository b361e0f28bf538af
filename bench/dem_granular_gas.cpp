// DEM throughput on one core: periodic granular gas (Hertz-Mindlin with history,
// e_p = 0.9, mu_p = 0.5, d = 75 um, rho = 1500, Y = 1e6, nu = 0.42, no gravity), velocities
// re-drawn to 0.2 m/s rms every 250 steps, dt = recommended step at 1 m/s impact speed.
//   BM_GranularGas/<phi x 100>/<n_side>: throughput matrix (counter particle_steps/s)
//   BM_Effect/<k>: phi = 0.3, N = 39304, effect sets k = 0 bare Hertz (frictionless, no
//   rotation), 1 +friction, 2 +rotation, 3 +cohesion plain, 4 +cohesion modified.
// After the run the cost of each effect is printed as a time ratio to the bare kernel
// (same process, same run).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"

namespace {

using namespace cgcm::dem;

constexpr double d = 75e-6, rho = 1500.0, v_rms = 0.2;
constexpr int redraw_interval = 250;

System make_gas(double phi, std::size_t n_side, Effects effects) {
  PeriodicBox box;
  Particles p = granular_gas(n_side, d, phi, rho, v_rms, 1234, box);
  SystemConfig c;
  c.box = box;
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, rho}};
  c.effects = effects;
  c.plain_vdw = {1e-19, 1e-9};
  c.modified_vdw = {1e-19, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
  c.max_impact_speed = 1.0;
  return System(c, std::move(p));
}

void run_gas(benchmark::State& state, System& s) {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 200; ++k) s.step();  // warm-up: contacts and history formed
  std::uint64_t steps = 0;
  for (auto _ : state) {
    s.step();
    if (++steps % redraw_interval == 0) redraw_velocities(s.particles(), v_rms, rng);
  }
  const double n = static_cast<double>(s.particles().n_owned);
  state.counters["N"] = n;
  state.counters["particle_steps/s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pairs/particle"] = static_cast<double>(s.neighbours().n_pairs()) / n;
  state.counters["rebuild_every"] = static_cast<double>(s.steps()) / static_cast<double>(s.rebuilds());
}

void BM_GranularGas(benchmark::State& state) {
  System s = make_gas(static_cast<double>(state.range(0)) / 100.0, static_cast<std::size_t>(state.range(1)),
                      {true, true, CohesionModel::none});
  run_gas(state, s);
}
BENCHMARK(BM_GranularGas)
    ->ArgsProduct({{10, 30, 50}, {22, 34, 46}})  // N = 10648, 39304, 97336
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

const Effects effect_sets[] = {
    {false, false, CohesionModel::none},     // bare Hertz
    {true, false, CohesionModel::none},      // + friction (Mindlin with history)
    {true, true, CohesionModel::none},       // + rotation
    {true, true, CohesionModel::plain},      // + cohesion eq. (2.8)
    {true, true, CohesionModel::modified}};  // + cohesion eq. (2.10)
const char* effect_names[] = {"bare Hertz", "+friction", "+friction +rotation", "+rotation +cohesion plain",
                              "+rotation +cohesion modified"};

void BM_Effect(benchmark::State& state) {
  System s = make_gas(0.3, 34, effect_sets[state.range(0)]);
  run_gas(state, s);
}
BENCHMARK(BM_Effect)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Captures per-iteration times to print the effect ratios at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) times_[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto bare = times_.find("BM_Effect/0/min_time:2.000");
    if (bare == times_.end()) return;
    std::printf("\nEffect cost at phi = 0.3, N = 39304 (CPU time per step / bare Hertz):\n");
    for (int k = 0; k < 5; ++k) {
      const auto it = times_.find("BM_Effect/" + std::to_string(k) + "/min_time:2.000");
      if (it != times_.end()) std::printf("  %-30s %.3f\n", effect_names[k], it->second / bare->second);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
