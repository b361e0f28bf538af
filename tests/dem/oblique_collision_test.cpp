// Oblique frictional impacts of two equal spheres: Coulomb bound on the impulses, the
// rigid-body gross-sliding limit, spin-up consistent with the tangential impulse and
// exact conservation of linear and angular momentum. The spheres start just touching
// (so no tangential offset builds up before contact) and the impulses are integrated in
// the contact frame from the recorded pair forces (the line of centres turns a little
// while the spheres slide past each other).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "solver/dem/system.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, r = 0.5 * d, rho = 1500.0, mu = 0.5, e = 0.9;
const double m = rho * std::numbers::pi / 6.0 * d * d * d;

struct Impact {
  double jn = 0, fn_abs = 0, ft_abs = 0;  // int f.n dt, int |f.n| dt, int |f_t| dt (on particle 0)
  double jt_lab = 0;                      // |tangential momentum change| of particle 0, lab frame
  double spin0 = 0, spin1 = 0;            // omega_z after the impact
  double lz0 = 0, lz1 = 0;                // total angular momentum about the origin
  double px = 0, py = 0;                  // total momentum after
};

Impact oblique(double vn, double vt) {
  SystemConfig c;
  c.box.length = {20 * d, 20 * d, 20 * d};
  // real stiffness (Y = 70 GPa): the contact lasts so briefly that the line of centres
  // hardly turns (v_t^2 t_c / (d v_n) < 1e-3), as the rigid-body impact theory assumes
  c.materials = {Material{7e10, 0.42, e, mu, rho}};
  c.effects = {true, true, CohesionModel::none};
  c.max_impact_speed = std::hypot(vn, vt);
  Particles p;
  p.add({10 * d - r, 10 * d, 10 * d}, {0.5 * vn, 0.5 * vt, 0}, r, rho, 0, 0);
  p.add({10 * d + r, 10 * d, 10 * d}, {-0.5 * vn, -0.5 * vt, 0}, r, rho, 0, 1);
  System s(c, std::move(p));
  auto lz = [&] {
    const Particles& q = s.particles();
    double l = 0;
    for (std::size_t i = 0; i < 2; ++i) l += q.mass[i] * cross(q.x[i], q.v[i]).z + q.omega[i].z / q.inv_inertia[i];
    return l;
  };
  Impact out;
  out.lz0 = lz();
  std::vector<PairForce> pairs;
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    s.step_and_record(pairs);
    bool contact = false;
    for (const PairForce& pf : pairs) {
      if (!pf.in_contact) continue;
      contact = true;
      const double sign = s.particles().id[pf.i] == 0 ? 1.0 : -1.0;  // force on particle 0
      const Vec3 n = (1.0 / norm(pf.r_ij)) * pf.r_ij;
      const Vec3 f = sign * pf.f_ij;
      const double fn = dot(f, n);
      out.jn += fn * s.dt();
      out.fn_abs += std::fabs(fn) * s.dt();
      out.ft_abs += norm(f - fn * n) * s.dt();
    }
    touched = touched || contact;
    if (touched && !contact) break;
  }
  const Particles& q = s.particles();
  const std::size_t a = q.id[0] == 0 ? 0 : 1, b = 1 - a;
  out.jt_lab = m * std::fabs(q.v[a].y - 0.5 * vt);
  out.spin0 = q.omega[a].z;
  out.spin1 = q.omega[b].z;
  out.lz1 = lz();
  out.px = q.mass[a] * q.v[a].x + q.mass[b] * q.v[b].x;
  out.py = q.mass[a] * q.v[a].y + q.mass[b] * q.v[b].y;
  return out;
}

TEST(ObliqueCollision, TangentialImpulseBoundedByCoulomb) {
  for (double angle_deg : {5.0, 20.0, 45.0, 70.0, 85.0}) {
    const double a = angle_deg * std::numbers::pi / 180.0;
    const Impact im = oblique(0.1 * std::cos(a), 0.1 * std::sin(a));
    // |f_t| <= mu_p |f_n| at every step, hence for the integrals
    EXPECT_LE(im.ft_abs, mu * im.fn_abs * (1.0 + 1e-12)) << "impact angle " << angle_deg << " deg";
    EXPECT_GT(im.ft_abs, 0.0);
    // normal impulse of a head-on impact m* (1 + e) v_n (the damping tail makes f_n
    // briefly tensile, so |f_n| integrates slightly above it)
    EXPECT_NEAR(im.jn, 0.5 * m * (1 + e) * 0.1 * std::cos(a), 0.01 * 0.5 * m * (1 + e) * 0.1 * std::cos(a))
        << "impact angle " << angle_deg << " deg";
  }
}

TEST(ObliqueCollision, GrossSlidingLimitAndSpin) {
  // Rigid-body analysis for equal spheres: the contact slips throughout when
  // v_t > (7/2) mu (1 + e) v_n (= 3.33 v_n here); then J_t = mu J_n and each sphere
  // spins up by |d omega| = J_t r / I = 5 J_t / (2 m r), both in the same sense.
  const double vn = 0.02, vt = 0.12;
  const Impact im = oblique(vn, vt);
  EXPECT_NEAR(im.ft_abs / (mu * im.fn_abs), 1.0, 0.01);
  const double jt = mu * 0.5 * m * (1 + e) * vn;  // rigid-body sliding limit
  EXPECT_NEAR(im.jt_lab, jt, 0.02 * jt);
  const double spin = 5.0 * jt / (2.0 * m * r);
  EXPECT_NEAR(std::fabs(im.spin0), spin, 0.02 * spin);
  EXPECT_LT(im.spin0, 0.0);  // f_t on particle 0 is along -y, arm along +x: spin about -z
  EXPECT_NEAR(im.spin0, im.spin1, 1e-12 * std::fabs(im.spin0));
}

TEST(ObliqueCollision, StickingImpactStaysBelowSlidingBound) {
  // Well below the sliding threshold the contact sticks for most of the impact: the
  // tangential impulse stays below the Coulomb bound, and below twice the impulse that
  // brings the contact point to rest (rolling), m v_t / 7 for equal spheres.
  const double vn = 0.1, vt = 0.01;
  const Impact im = oblique(vn, vt);
  EXPECT_LT(im.ft_abs, 0.9 * mu * im.fn_abs);
  // full stick with tangential restitution beta_t in [-1, 1]: J_t = (1 + beta_t) m v_t / 7
  EXPECT_LT(im.jt_lab, 2.0 * m * vt / 7.0);
  EXPECT_GT(im.jt_lab, 0.0);
}

TEST(ObliqueCollision, MomentumAndAngularMomentumConserved) {
  const Impact im = oblique(0.1, 0.1);
  EXPECT_NEAR(im.px, 0.0, 1e-14 * m * 0.1);
  EXPECT_NEAR(im.py, 0.0, 1e-14 * m * 0.1);
  EXPECT_NEAR(im.lz1, im.lz0, 1e-12 * m * 0.1 * d);
}

}  // namespace
}  // namespace cgcm::dem
