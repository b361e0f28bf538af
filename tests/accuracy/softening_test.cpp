// Sweep 2 reduced: the capture speed of a head-on cohesive impact with the modified
// model (eq. 2.10) stays at the real-particle value (plain eq. 2.8 at Y^R = 7e10 Pa)
// across two decades of Y^S, while the plain model with the soft modulus moves by
// several times; softer gases spend more time in contact.
#include <gtest/gtest.h>

#include <cmath>

#include "reproduce/accuracy/capture.hpp"
#include "reproduce/accuracy/clusters.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/gas.hpp"

namespace cgcm::accuracy {
namespace {

using cgcm::dem::CohesionModel;

CaptureResult capture(double youngs, CohesionModel model, double hamaker) {
  CaptureSpec s;
  s.youngs = youngs;
  s.cohesion = {model, hamaker};
  return capture_speed(s);
}

void check_softening(double hamaker) {
  // bisection to 1 %: the tolerance 3 % is the bracket plus the dt error at t_c/50
  // (measured: modified within 0.5 % at Y^S = 1e6, 1e7, 1e8, for Bo* = 96 and 3840)
  const double reference = capture(young_real, CohesionModel::plain, hamaker).speed;
  double previous_plain = 1e300;
  for (double y : {1e6, 1e7, 1e8}) {
    const double modified = capture(y, CohesionModel::modified, hamaker).speed;
    EXPECT_NEAR(modified / reference, 1.0, 0.03) << "modified, Y^S = " << y;
    const double plain = capture(y, CohesionModel::plain, hamaker).speed;
    // measured plain/reference: 9.7, 4.6, 2.4 (Bo* = 96); 25, 12, 5.4 (Bo* = 3840)
    EXPECT_GT(plain / reference, 2.0) << "plain, Y = " << y;
    EXPECT_LT(plain, previous_plain) << "plain, Y = " << y << ": drifts towards the reference as Y grows";
    previous_plain = plain;
  }
}

TEST(Softening, CaptureSpeedBo96) { check_softening(1e-19); }

TEST(Softening, CaptureSpeedBo3840) { check_softening(4e-18); }

TEST(Softening, RestitutionCurveModifiedMatchesReal) {
  // e_coh at 1.5, 2, 4 and 8 times the real capture speed, Bo* = 960; measured
  // |modified - real| <= 0.003 at Y^S = 1e6; the plain soft model still captures at 4 v_c
  const double a = 1e-18;
  const double vc = capture(young_real, CohesionModel::plain, a).speed;
  for (double f : {1.5, 2.0, 4.0, 8.0}) {
    ImpactSpec s;
    s.speed = f * vc;
    s.cohesion = {CohesionModel::plain, a};
    s.youngs = young_real;
    const double real = head_on_impact(s).restitution;
    s.youngs = 1e6;
    s.cohesion.model = CohesionModel::modified;
    const double modified = head_on_impact(s).restitution;
    EXPECT_GT(real, 0.0) << f << " v_c";
    EXPECT_NEAR(modified, real, 0.01) << f << " v_c";
    if (f <= 4.0) {
      s.cohesion.model = CohesionModel::plain;
      EXPECT_TRUE(head_on_impact(s).captured) << "plain, Y = 1e6, " << f << " v_c";
    }
  }
}

TEST(Softening, ContactsPerParticleScaleAsContactTime) {
  // cooling gas (512 spheres, phi = 0.1): the number of contacts per particle is the
  // collision rate times t_c ~ Y^(-2/5): a factor 100^(2/5) = 6.3 between Y = 1e5 and
  // 1e7 Pa (measured 6.0); the softer gas cools more slowly than Haff's law
  GasSpec g;
  g.n_side = 8;
  g.youngs = 1e5;
  const CoolingResult soft = haff_cooling(g, 0.5);
  g.youngs = 1e7;
  const CoolingResult stiff = haff_cooling(g, 0.5);
  EXPECT_NEAR(soft.contact_fraction / stiff.contact_fraction, std::pow(100.0, 0.4), 0.25 * std::pow(100.0, 0.4));
  EXPECT_NEAR(stiff.z_measured / stiff.z_kinetic, 1.0, 0.03);
  EXPECT_LT(soft.slope_ratio, stiff.slope_ratio);
}

TEST(Softening, CohesiveGasCoordinationModifiedStaysPut) {
  // 512 frictional spheres, Bo* = 960, 10 mean free times: measured coordination numbers
  // modified 0.78, 0.79, 0.76 at Y^S = 1e6, 1e7, 1e8 (realisation spread ~2 %); plain at
  // Y = 1e6: 3.4 (large clusters). Tolerance 15 % on the modified pair, plain > 2x.
  ClusterGasSpec s;
  s.model = CohesionModel::modified;
  s.youngs = 1e6;
  const ClusterResult soft = cohesive_gas(s);
  s.youngs = 1e7;
  const ClusterResult stiffer = cohesive_gas(s);
  EXPECT_NEAR(stiffer.coordination / soft.coordination, 1.0, 0.15);
  EXPECT_NEAR(stiffer.mean_cluster / soft.mean_cluster, 1.0, 0.15);
  s.model = CohesionModel::plain;
  s.youngs = 1e6;
  const ClusterResult plain = cohesive_gas(s);
  EXPECT_GT(plain.coordination, 2.0 * soft.coordination);
  EXPECT_GT(plain.mean_cluster, 2.0 * soft.mean_cluster);
}

}  // namespace
}  // namespace cgcm::accuracy
