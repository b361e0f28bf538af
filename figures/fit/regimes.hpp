#pragma once
// The regime split of the two-branch closures of Table 2, y = min(a f(state), b h(state)):
//   mu_s   = min(alpha_mus_g * mu_s,g|_1, (2 + alpha_0)/6 * mu_s,c|_1)   eq. (3.13)
//   J_coll = min(alpha_Jg * J_g|_1,     alpha_J0 * J_0)                 eq. (3.23) at div u_s = 0
// where f, h are the branch shapes with the coefficient set to 1. Each bin belongs to the
// branch that is active (the smaller one) under the current estimate of (a, b); each
// coefficient is then a weighted linear fit over its own bins.
//
// Rule (fit_min_of_two):
//   1. Branch 1 is active iff a f_i <= b h_i, i.e. iff x_i = f_i / h_i <= b / a: under any
//      (a, b) the assignment is a split of the bins sorted by x. Every split k (first k bins
//      of the x order to branch 1, k = 0..n) is fitted branch by branch, and the split whose
//      (a_k, b_k) gives the smallest chi2 of the whole min() model is the start (an empty
//      branch has coefficient +inf: never active).
//   2. Fixed point: reassign every bin to its active branch under the current (a, b),
//      refit both, repeat until no bin changes branch (at most max_iterations; a cycle
//      stops at the assignment of lowest chi2 and is reported).
// Requires f_i > 0 and h_i > 0.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "figures/fit/nonlinear_least_squares.hpp"

namespace cgcm::fit {

enum class Branch : unsigned char { first, second };

// Active branch of min(a f_i, b h_i) for every i: first where a f_i <= b h_i. a or b may be
// +inf (that branch is never active unless both are).
[[nodiscard]] std::vector<Branch> active_branches(std::span<const double> f, std::span<const double> h, double a,
                                                  double b);

struct MinOfTwoFit {
  LeastSquaresResult first, second;  // a over branch-1 bins, b over branch-2 bins (1 parameter each)
  std::vector<Branch> branch;        // final assignment, one per point
  std::size_t n_first = 0, n_second = 0;
  int iterations = 0;                // fixed-point iterations after the split search
  bool fixed_point = false;          // the final assignment is the active one under (a, b)
  double chi2_min_model = 0.0;       // chi2 of min(a f, b h) over all points
  std::string note;                  // e.g. a cycle
};

[[nodiscard]] MinOfTwoFit fit_min_of_two(std::span<const double> y, std::span<const double> se,
                                         std::span<const double> f, std::span<const double> h,
                                         DataRequirement req = {}, int max_iterations = 50);

}  // namespace cgcm::fit
