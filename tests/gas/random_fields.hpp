#pragma once
// A Gaussian random field of zero mean (the right-hand side of the periodic pressure
// equation must have zero mean), shared by the serial and distributed pressure tests and
// bench/mpi/hypre_pressure_bench.cpp.
#include <cstddef>
#include <random>
#include <vector>

namespace cgcm::gas::testing {

inline std::vector<double> random_zero_mean(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  std::vector<double> v(n);
  double m = 0.0;
  for (double& x : v) m += (x = nd(rng));
  m /= static_cast<double>(n);
  for (double& x : v) x -= m;
  return v;
}

}  // namespace cgcm::gas::testing
