#include "reproduce/ode/two_fluid_0d.hpp"

#include <cmath>

namespace cgcm::ode {

TwoFluidParams TwoFluidParams::from(const closures::Parameters& p, double phi, physics::DragModel m) {
  TwoFluidParams tp;
  tp.phi = phi;
  tp.d = p.d;
  tp.rho_p = p.rho_s;
  tp.rho_g = p.rho_g;
  tp.mu_g = p.mu_g;
  tp.g = p.g;
  tp.drag.model = m;
  return tp;
}

double two_fluid_beta(const TwoFluidParams& tp, double slip) {
  physics::DragState s;
  s.d = tp.d;
  s.eps = 1.0 - tp.phi;
  s.slip = std::abs(slip);
  s.rho_g = tp.rho_g;
  s.mu_g = tp.mu_g;
  return tp.drag.beta(s);
}

void two_fluid_rhs(const TwoFluidParams& tp, double v, double u, double& dv, double& du) {
  const double eps = 1.0 - tp.phi;
  const double w = u - v;
  const double exchange = two_fluid_beta(tp, w) * w;
  const double drive = tp.phi * eps * (tp.rho_p - tp.rho_g) * tp.g;
  dv = (exchange - drive) / (tp.phi * tp.rho_p);
  du = (-exchange + drive) / (eps * tp.rho_g);
}

TwoFluidResult integrate_two_fluid(const TwoFluidParams& tp, const std::vector<double>& t_out, double rtol,
                                   double atol, double v0, double u0) {
  Rhs rhs = [&tp](double, const double* y, double* ydot) { two_fluid_rhs(tp, y[0], y[1], ydot[0], ydot[1]); };
  CvodeOptions co;
  co.rtol = rtol;
  co.atol = {atol};
  Context ctx;
  Cvode cv(ctx, rhs, 0.0, {v0, u0}, co);
  TwoFluidResult r;
  for (const double t : t_out) {
    r.flag = cv.advance(t);
    if (r.flag < 0) break;
    const auto y = cv.y();
    r.samples.push_back({cv.t(), y[0], y[1], y[1] - y[0]});
  }
  r.stats = cv.stats();
  return r;
}

KinsolResult two_fluid_steady_slip(const TwoFluidParams& tp) {
  const double eps = 1.0 - tp.phi;
  const double drive = tp.phi * eps * (tp.rho_p - tp.rho_g) * tp.g;
  // Stokes estimate as the first guess: beta_St w = drive.
  const double beta_st = 18.0 * tp.mu_g * tp.phi / (tp.d * tp.d);
  Context ctx;
  Residual F = [&](const double* x, double* out) {
    const double w = std::exp(x[0]);
    out[0] = std::log(two_fluid_beta(tp, w) * w / drive);
  };
  KinsolResult kr = kinsol_solve(ctx, F, {std::log(drive / beta_st)});
  if (!kr.u.empty()) kr.u[0] = std::exp(kr.u[0]);
  return kr;
}

double two_fluid_relaxation_time(const TwoFluidParams& tp, double w) {
  const double h = 1e-6 * w;
  const double dF = (two_fluid_beta(tp, w + h) * (w + h) - two_fluid_beta(tp, w - h) * (w - h)) / (2.0 * h);
  const double eps = 1.0 - tp.phi;
  return 1.0 / (dF * (1.0 / (eps * tp.rho_g) + 1.0 / (tp.phi * tp.rho_p)));
}

}  // namespace cgcm::ode
