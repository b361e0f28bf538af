// Lambert W0: exactness on [0, 1e12] (checked by the defining identity in long double and
// by published constants), W(x)/x near 0, and the paper's Winitzki approximation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "closures/lambert_w.hpp"

namespace {

using cgcm::closures::lambert_w0;
using cgcm::closures::lambert_w0_over_x;
using cgcm::closures::lambert_w0_winitzki;

// Relative error of w as W0(x), from the residual of w e^w = x in long double:
// dw = (w e^w - x) / (e^w (1 + w)).
long double relative_error(double x, double w) {
  const long double lw = w;
  const long double ew = std::exp(lw);
  const long double dw = (lw * ew - static_cast<long double>(x)) / (ew * (1.0L + lw));
  return std::abs(dw / lw);
}

TEST(LambertW, PublishedConstants) {
  EXPECT_NEAR(lambert_w0(1.0), 0.567143290409783872999968662210, 1e-16);  // omega constant
  EXPECT_NEAR(lambert_w0(std::numbers::e), 1.0, 1e-16);
  EXPECT_NEAR(lambert_w0(10.0), 1.745528002740699383074301, 4e-16);
  EXPECT_NEAR(lambert_w0(-1.0 / std::numbers::e), -1.0, 1e-12);
  EXPECT_EQ(lambert_w0(0.0), 0.0);
  EXPECT_TRUE(std::isinf(lambert_w0(std::numeric_limits<double>::infinity())));
}

TEST(LambertW, RelativeErrorBelow1e14OnZeroToTera) {
  long double worst = 0.0L;
  for (double lx = -300.0; lx <= 12.0; lx += 0.01) {
    const double x = std::pow(10.0, lx);
    worst = std::max(worst, relative_error(x, lambert_w0(x)));
  }
  EXPECT_LT(worst, 1e-14L);
}

TEST(LambertW, OverXIsStableAtZero) {
  EXPECT_EQ(lambert_w0_over_x(0.0), 1.0);
  for (double x : {1e-300, 1e-200, 1e-20, 1e-10, 1e-5}) {
    // W(x)/x = sum_n (-n)^(n-1)/n! x^(n-1) = 1 - x + 3/2 x^2 - 8/3 x^3 + 125/24 x^4 - ...
    const double series = 1.0 - x * (1.0 - x * (1.5 - x * (8.0 / 3.0 - x * 125.0 / 24.0)));
    EXPECT_NEAR(lambert_w0_over_x(x), series, 1e-15) << x;
  }
  EXPECT_NEAR(lambert_w0_over_x(1.0), 0.567143290409783873, 1e-15);
}

TEST(LambertW, WinitzkiAsThePaperQuotesIt) {
  // Within 0.73 % for x >= 1 (errata #4, rounded: the maximum, found independently in Python, is 0.73125 % at x ~ 3.3e3) ...
  for (double lx = 0.0; lx <= 12.0; lx += 0.05) {
    const double x = std::pow(10.0, lx);
    EXPECT_LT(std::abs(lambert_w0_winitzki(x) / lambert_w0(x) - 1.0), 7.32e-3) << x;
  }
  // ... but not a valid W near 0: it gives ~3e-4 instead of 0, so W/x would explode.
  EXPECT_GT(lambert_w0_winitzki(0.0), 1e-4);
}

TEST(LambertW, OutsideDomainIsAClearError) {
  EXPECT_THROW((void)lambert_w0(-1.0), std::domain_error);
  EXPECT_THROW((void)lambert_w0(std::nan("")), std::domain_error);
}

}  // namespace
