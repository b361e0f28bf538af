// Cohesive head-on collisions against the energy balance behind eq. (3.33).
//
// Work of adhesion (derived here): the van der Waals force depends on the gap only, so
// it is conservative: approach from s_max to contact releases
//   W_adh = F_sat s_sat + int_{s_sat}^{s_max} F(s) ds
// (plain, eq. 2.8: F_sat = F_vdw(A, s_min), s_sat = s_min, F = F_vdw(A, s); modified,
// eq. 2.10: F_sat = F_vdw(A^S, s_min^R), s_sat = s_min^S, F = F_vdw(A^R, s - s_o)),
// and separation takes it back. The damped contact returns e^2 of the kinetic energy it
// receives, ½ m* v^2 + W_adh, so the energy leaving is e^2 (½ m* v^2 + W_adh) - W_adh:
//   e_coh^2 = e^2 - W_coh / (½ m* v^2),  W_coh = (1 - e^2) W_adh,
// with capture below v_c = sqrt(2 W_coh / (e^2 m*)). This neglects the cohesive force
// inside the contact against the elastic one (a few per cent at v_c here): the
// tolerances below are set from that ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/dem/system.hpp"
#include "solver/physics/van_der_waals.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, r = 0.5 * d, rho = 1500.0, e = 0.5;
constexpr double hamaker = 1e-19, s_min_real = 1e-9;
const double m = rho * std::numbers::pi / 6.0 * d * d * d;
const double theta = std::pow(1e6 / 7e10, 0.4);

// int_a^b F_vdw(A, s - shift) ds by composite Simpson in u = ln(s - shift)
double vdw_work(double a_h, double a, double b, double shift) {
  const int n = 20000;
  const double ua = std::log(a - shift), ub = std::log(b - shift), h = (ub - ua) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double g = std::exp(ua + k * h);
    const double f = physics::vdw_force(a_h, g, r, r) * g;
    sum += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

double w_adh_plain() {
  return physics::vdw_force(hamaker, s_min_real, r, r) * s_min_real + vdw_work(hamaker, s_min_real, 0.25 * 2 * r, 0.0);
}
double w_adh_modified(double s_min_soft, double s_o) {
  return physics::vdw_force(theta * hamaker, s_min_real, r, r) * s_min_soft +
         vdw_work(hamaker, s_min_soft, 0.25 * 2 * r, s_o);
}

// Relative rebound speed / impact speed (0 when captured) for an impact starting at s_max.
double cohesive_rebound(CohesionModel model, double youngs, double v) {
  SystemConfig c;
  c.box.length = {20 * d, 20 * d, 20 * d};
  c.materials = {Material{youngs, 0.42, e, 0.0, rho}};
  c.effects = {false, false, model};
  c.plain_vdw = {hamaker, s_min_real};
  c.modified_vdw = {hamaker, theta, s_min_real, 1.641e-7, 1.548e-7};
  c.max_impact_speed = v;
  {  // t_c / 200: the damping's O(dt) restitution error (velocity Verlet, damping on the half-step velocity) stays < 0.1 %
    const double ys = youngs / (2 * (1 - 0.42 * 0.42));
    c.dt = 2.8683 * std::pow(0.25 * m * m / (0.5 * r * ys * ys * v), 0.2) / 200;
  }
  Particles p;
  const double s_max = 0.25 * 2 * r;
  const double x0 = 10 * d - r - 0.4999 * s_max, x1 = 10 * d + r + 0.4999 * s_max;
  p.add({x0, 10 * d, 10 * d}, {0.5 * v, 0, 0}, r, rho, 0, 0);
  p.add({x1, 10 * d, 10 * d}, {-0.5 * v, 0, 0}, r, rho, 0, 1);
  System s(c, std::move(p));
  // long enough to come back out of s_max at e v, or to be sure of a capture
  const double t_end = 6.0 * s_max / v;
  while (s.time() < t_end) {
    s.step();
    const Particles& q = s.particles();
    if (norm(q.x[0] - q.x[1]) > 2 * r + 1.01 * s_max && dot(q.x[0] - q.x[1], q.v[0] - q.v[1]) > 0)
      return norm(q.v[0] - q.v[1]) / v;
  }
  return 0.0;
}

// Independent reference: the same head-on impact as a 1D ODE for the gap s, with
// m* s'' = F_hertz(-s) + F_damp(-s, s') - F_vdw(s), integrated by classical RK4 with a step
// of t_c/2000 near contact (written out here from eqs. 2.3, 2.6, 2.8-2.10).
double reference_rebound(CohesionModel model, double youngs, double v0) {
  const double ms = 0.5 * m, reff = 0.5 * r, nu = 0.42;
  const double ys = youngs / (2 * (1 - nu * nu));
  const double lb = std::log(e), beta = lb / std::sqrt(lb * lb + std::numbers::pi * std::numbers::pi);
  const double s_max = 0.5 * r;
  const auto f_coh = [&](double s) {
    if (model == CohesionModel::plain) return physics::vdw_force(hamaker, std::max(s, s_min_real), r, r);
    if (s <= 1.641e-7) return physics::vdw_force(theta * hamaker, s_min_real, r, r);
    return physics::vdw_force(hamaker, s - 1.548e-7, r, r);
  };
  const auto acc = [&](double s, double v) {
    double f = 0.0;
    if (s < 0) {
      const double dl = -s, srd = std::sqrt(reff * dl);
      f += 4.0 / 3.0 * ys * srd * dl + 2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * ys * srd * ms) * v;
    }
    if (s < s_max) f -= f_coh(s);
    return f / ms;
  };
  const double tc = 2.8683 * std::pow(ms * ms / (reff * ys * ys * v0), 0.2);
  double s = 0.9998 * s_max, v = -v0, t = 0;
  while (t < 6 * s_max / v0) {
    const double h = s < 2e-7 ? tc / 2000 : tc / 50;
    const double k1s = v, k1v = acc(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = acc(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = acc(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = acc(s + h * k3s, v + h * k3v);
    s += h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    if (s > 1.01 * s_max && v > 0) return v / v0;
  }
  return 0.0;
}

double energy_balance(double w_coh, double v) {
  const double e2 = e * e - w_coh / (0.5 * 0.5 * m * v * v);
  return e2 > 0 ? std::sqrt(e2) : 0.0;
}

TEST(CohesiveCollision, WorkOfAdhesionOfBothModelsAgree) {
  // eq. (2.12) is exactly the statement W_adh(modified, Y^S) = W_adh(plain, Y^R): a
  // check of the Table 1 values s_min^S, s_o against an independent quadrature
  const double wp = w_adh_plain(), wm = w_adh_modified(1.641e-7, 1.548e-7);
  EXPECT_NEAR(wm / wp, 1.0, 0.01) << "W plain " << wp << " J, modified " << wm << " J";
}

void check_model(CohesionModel model, double youngs, double w_adh) {
  const double w_coh = (1 - e * e) * w_adh;
  const double vc = std::sqrt(2 * w_coh / (e * e * 0.5 * m));
  EXPECT_EQ(cohesive_rebound(model, youngs, 0.8 * vc), 0.0) << "captured at 0.8 v_c = " << 0.8 * vc;
  EXPECT_GT(cohesive_rebound(model, youngs, 1.25 * vc), 0.0) << "rebound at 1.25 v_c = " << 1.25 * vc;
  double previous_gap = 1.0;
  for (double f : {1.5, 2.0, 4.0, 8.0}) {
    const double v = f * vc;
    const double got = cohesive_rebound(model, youngs, v);
    // the DEM against the independent ODE solution of the same model
    EXPECT_NEAR(got, reference_rebound(model, youngs, v), 0.005 * e) << "v = " << f << " v_c";
    // against the energy balance: it neglects the cohesive force inside the contact, so
    // it overpredicts e_coh by an amount that vanishes as the impact gets harder
    const double balance = energy_balance(w_coh, v);
    const double gap = (balance - got) / balance;
    EXPECT_GT(gap, -0.005) << "v = " << f << " v_c: e_coh " << got << ", energy balance " << balance;
    EXPECT_LT(gap, previous_gap) << "v = " << f << " v_c: e_coh " << got << ", energy balance " << balance;
    std::printf("  %s v = %.1f v_c: e_coh = %.4f, energy balance %.4f (%.1f %%)\n",
                model == CohesionModel::plain ? "plain" : "modified", f, got, balance, 100 * gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 0.02) << "at 8 v_c the energy balance should hold to 2 %";
}

TEST(CohesiveCollision, PlainModelWithRealStiffness) {
  check_model(CohesionModel::plain, 7e10, w_adh_plain());
}

TEST(CohesiveCollision, ModifiedModelWithSoftStiffness) {
  check_model(CohesionModel::modified, 1e6, w_adh_modified(1.641e-7, 1.548e-7));
}

}  // namespace
}  // namespace cgcm::dem
