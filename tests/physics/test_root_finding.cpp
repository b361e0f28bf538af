// The bracketed root finder of solver/physics/root_finding.hpp (Boost.Math TOMS 748 behind the
// callers' checks): closed-form roots to the stated tolerance, either bracket order, an exact
// zero at an end, and the errors the physics callers turn into their own messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "solver/physics/root_finding.hpp"

namespace cp = cgcm::physics;

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
}

TEST(RootFinding, ClosedFormRootsToTheTolerance) {
  const double cbrt2 = std::cbrt(2.0);
  EXPECT_NEAR(cp::bracketed_root([](double x) { return x * x * x - 2.0; }, 0.0, 5.0) / cbrt2, 1.0, 16.0 * kEps);
  EXPECT_NEAR(cp::bracketed_root([](double x) { return x * x * x - 2.0; }, 5.0, 0.0) / cbrt2, 1.0, 16.0 * kEps);
  // steep near one end, like eq. (2.11)'s 1/s^2 force: root of 1/x^2 - 1e6 at 1e-3
  EXPECT_NEAR(cp::bracketed_root([](double x) { return 1.0 / (x * x) - 1e6; }, 1e-9, 1.0) / 1e-3, 1.0, 16.0 * kEps);
  // an absolute tolerance stops early: 1e-6 wide bracket at most
  const double r = cp::bracketed_root([](double x) { return std::cos(x) - x; }, 0.0, 1.0, cp::RootTolerance{1e-6, 0.0, 200});
  EXPECT_NEAR(r, 0.7390851332151607, 2e-6);
}

TEST(RootFinding, ExactZeroAtAnEndIsReturned) {
  EXPECT_EQ(cp::bracketed_root([](double x) { return x - 1.0; }, 1.0, 3.0), 1.0);
  EXPECT_EQ(cp::bracketed_root([](double x) { return x - 3.0; }, 1.0, 3.0), 3.0);
}

TEST(RootFinding, NoSignChangeOrNonFiniteValuesThrowWithTheCallersName) {
  try {
    (void)cp::bracketed_root([](double x) { return x * x + 1.0; }, -1.0, 1.0, {}, "eq. (9.9)");
    FAIL() << "no throw";
  } catch (const cp::RootFindingError& e) {
    EXPECT_NE(std::string(e.what()).find("eq. (9.9): no sign change"), std::string::npos) << e.what();
  }
  // undefined between the ends: the first interior point lands there
  const auto gap = [](double x) { return x < 0.4 ? -1.0 : (x > 0.6 ? 1.0 : std::nan("")); };
  EXPECT_THROW((void)cp::bracketed_root(gap, 0.0, 1.0), cp::RootFindingError);
  EXPECT_THROW((void)cp::bracketed_root([](double) { return std::nan(""); }, 0.0, 1.0), cp::RootFindingError);
}
