// The RAII wrappers on problems with closed-form answers.
#include <gtest/gtest.h>

#include <cmath>

#include "reproduce/ode/integrate.hpp"
#include "reproduce/ode/sundials.hpp"

namespace cgcm::ode {
namespace {

TEST(SundialsWrappers, CvodeDecayRootAndRestartKeepCounters) {
  Context ctx;
  CvodeOptions o;
  o.rtol = 1e-11;
  o.atol = {1e-14};
  Cvode cv(ctx, [](double, const double* y, double* yd) { yd[0] = -3.0 * y[0]; }, 0.0, {1.0}, o);
  cv.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] - 0.5; });
  const RunResult r = run_with_events(cv, {1.0}, {});
  ASSERT_GE(r.flag, 0);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].t, std::log(2.0) / 3.0, 1e-10);
  EXPECT_EQ(r.events[0].info[0], -1);
  EXPECT_NEAR(cv.y()[0] / std::exp(-3.0), 1.0, 1e-9);
  EXPECT_EQ(r.stats.restarts, 1);
  EXPECT_GT(r.stats.steps, 0);
  EXPECT_GT(r.stats.newton_iters, 0);
}

TEST(SundialsWrappers, KinsolSquareRoot) {
  Context ctx;
  const KinsolResult k = kinsol_solve(ctx, [](const double* u, double* F) { F[0] = u[0] * u[0] - 2.0; }, {1.0});
  ASSERT_TRUE(k.ok()) << k.flag_name();
  EXPECT_NEAR(k.u[0], std::sqrt(2.0), 1e-12);
  EXPECT_GT(k.stats.newton_iters, 0);
}

TEST(SundialsWrappers, ErkDecay) {
  Context ctx;
  ErkOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  Erk erk(ctx, [](double, const double* y, double* yd) { yd[0] = -y[0]; }, 0.0, {1.0}, o);
  ASSERT_GE(erk.advance(2.0), 0);
  EXPECT_NEAR(erk.y()[0] / std::exp(-2.0), 1.0, 1e-8);
  EXPECT_GT(erk.stats().rhs_evals, erk.stats().steps);
}

}  // namespace
}  // namespace cgcm::ode
