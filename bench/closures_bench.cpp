// Cell-evaluations per second of the Table 2 closures, as a two-fluid code would call
// them: one evaluation per cell per time step over a field of varied states.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "closures/evaluate.hpp"
#include "closures/lambert_w.hpp"

namespace {

std::vector<cgcm::closures::State> random_cells(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> phi(0.0, 0.6), logT(-8.0, -1.0), div(-100.0, 100.0), gd(0.0, 200.0);
  std::vector<cgcm::closures::State> cells(n);
  for (auto& c : cells) c = {phi(rng), std::pow(10.0, logT(rng)), div(rng), gd(rng)};
  return cells;
}

void BM_NonCohesiveCell(benchmark::State& st) {
  const auto cells = random_cells(4096);
  cgcm::closures::Parameters p;
  for (auto _ : st) {
    for (const auto& c : cells) benchmark::DoNotOptimize(cgcm::closures::evaluate_non_cohesive(c, p));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * cells.size()));
  st.SetLabel("items = cell evaluations (p, mu_b, mu_s, J_coll and their branches)");
}
BENCHMARK(BM_NonCohesiveCell);

void BM_CohesiveCell(benchmark::State& st) {
  const auto cells = random_cells(4096);
  cgcm::closures::Parameters p;
  p.hamaker = 1e-18;
  for (auto _ : st) {
    for (const auto& c : cells) {
      benchmark::DoNotOptimize(cgcm::closures::evaluate_non_cohesive(c, p));
      benchmark::DoNotOptimize(cgcm::closures::evaluate_cohesive(c, p));
    }
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * cells.size()));
  st.SetLabel("items = cell evaluations (non-cohesive set + p_coh, tau_y, W(x)/x, e_coh, PTE rhs)");
}
BENCHMARK(BM_CohesiveCell);

void BM_LambertW(benchmark::State& st) {
  std::vector<double> xs(4096);
  for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = std::pow(10.0, -6.0 + 18.0 * static_cast<double>(i) / 4096.0);
  for (auto _ : st) {
    for (double x : xs) benchmark::DoNotOptimize(cgcm::closures::lambert_w0(x));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * xs.size()));
}
BENCHMARK(BM_LambertW);

void BM_LambertWWinitzki(benchmark::State& st) {
  std::vector<double> xs(4096);
  for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = std::pow(10.0, -6.0 + 18.0 * static_cast<double>(i) / 4096.0);
  for (auto _ : st) {
    for (double x : xs) benchmark::DoNotOptimize(cgcm::closures::lambert_w0_winitzki(x));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * xs.size()));
}
BENCHMARK(BM_LambertWWinitzki);

}  // namespace

BENCHMARK_MAIN();
