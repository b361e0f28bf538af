// Issue 7, item 5, label slow: the cooling ODE against the DEM with 8000 spheres and three
// seeds; separates the two causes of the phi = 0.3 disagreement (g0 of eq. 3.6 against
// Carnahan-Starling, soft against stiff contacts) and repeats phi = 0.3 at v_rms = 0.05 m/s,
// where the paper's soft contacts are 3x shorter relative to the free time (t_c omega_E
// ~ T^0.4). Bands and transient as in dem_cooling.hpp; the README table comes from here.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/ode/dem_cooling.hpp"

namespace cgcm::ode::test {
namespace {

constexpr std::size_t kN = 8000;
constexpr int kSeeds = 3;

enum class Expect { in_band, above_kinetic_band };

void sweep(CrossCheckCase c, Expect expect) {
  c.n_particles = kN;
  double sum = 0.0, sum2 = 0.0, slope = 0.0;
  for (int k = 0; k < kSeeds; ++k) {
    c.seed = 11 + 7 * static_cast<std::uint64_t>(k);
    const CrossCheck r = run_cross_check(c);
    print_cross_check(c, r, k == 0);
    ASSERT_GE(r.cvode_flag, 0);
    const double delta = kinetic_rate_tolerance + (expect == Expect::in_band ? r.contact_over_free : 0.0);
    const Band b = ratio_band(delta, c.decay);
    for (const auto& row : r.rows) {
      if (expect == Expect::in_band) {
        EXPECT_GE(row.T_dem / row.T_ode, b.lo) << "seed " << c.seed << " t = " << row.t;
        EXPECT_LE(row.T_dem / row.T_ode, b.hi) << "seed " << c.seed << " t = " << row.t;
      }
    }
    if (expect == Expect::above_kinetic_band) {
      EXPECT_GT(r.ratio_end(), b.hi) << "seed " << c.seed;
    }
    sum += r.ratio_end();
    sum2 += r.ratio_end() * r.ratio_end();
    slope += r.rate_ratio;
  }
  const double mean = sum / kSeeds, sd = std::sqrt(std::max(0.0, sum2 / kSeeds - mean * mean));
  std::printf("  TABLE phi %.2f mu_p %.1f Y %.0e alpha_g0 %.2f v_rms %.2f: T_DEM/T_ODE end %.4f +- %.4f (seeds), "
              "slope ratio %.4f\n",
              c.phi, c.mu_p, c.youngs, c.alpha_g0, c.v_rms, mean, sd, slope / kSeeds);
  // finite-N noise: the seed-to-seed scatter of the end ratio stays at the per cent level
  EXPECT_LT(sd, 0.02);
}

TEST(OdeDemCrossCheckLarge, DilutePaper) {
  for (double mu : {0.0, 0.5}) {
    CrossCheckCase c;
    c.phi = 0.1;
    c.mu_p = mu;
    sweep(c, Expect::in_band);
  }
}

TEST(OdeDemCrossCheckLarge, ModerateSeparatesTheCauses) {
  for (double mu : {0.0, 0.5}) {
    CrossCheckCase c;
    c.phi = 0.3;
    c.mu_p = mu;
    sweep(c, Expect::above_kinetic_band);  // paper: Y = 1e6, eq. 3.6
    c.alpha_g0 = 0.0;
    sweep(c, Expect::in_band);  // Y = 1e6, Carnahan-Starling (t_c omega_E ~ 0.3 widens the band)
    c.youngs = 1e8;
    sweep(c, Expect::in_band);  // stiff, Carnahan-Starling
    c.alpha_g0 = 0.58;
    sweep(c, Expect::above_kinetic_band);  // stiff, eq. 3.6: g0 alone is outside the band
  }
}

TEST(OdeDemCrossCheckLarge, ModerateSlowerGas) {
  for (double mu : {0.0, 0.5}) {
    CrossCheckCase c;
    c.phi = 0.3;
    c.mu_p = mu;
    c.v_rms = 0.05;
    sweep(c, Expect::above_kinetic_band);  // paper closure
    c.alpha_g0 = 0.0;
    sweep(c, Expect::in_band);  // Carnahan-Starling
  }
}

}  // namespace
}  // namespace cgcm::ode::test
