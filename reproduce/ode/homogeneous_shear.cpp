#include "reproduce/ode/homogeneous_shear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "closures/cohesive.hpp"

namespace cgcm::ode {

using closures::Parameters;

namespace {
bool eq334(const Parameters& p, ShearModel m) {
  return m == ShearModel::cohesive && p.cohesive_pte_form == closures::CohesivePteForm::eq334;
}
}  // namespace

double shear_production(const Parameters& p, double phi, double T, double gd, ShearModel m) {
  if (m == ShearModel::cohesive && !eq334(p, m)) return closures::cohesive_production(phi, T, 0.0, gd, p);
  return closures::production(phi, T, 0.0, gd, p);
}
double shear_dissipation(const Parameters& p, double phi, double T, double gd, ShearModel m) {
  if (eq334(p, m)) return closures::dissipation(phi, T, 0.0, closures::cohesive_restitution(T, p), p);
  return m == ShearModel::cohesive ? closures::cohesive_dissipation(phi, T, 0.0, gd, p)
                                   : closures::dissipation(phi, T, 0.0, p);
}
double shear_dTdt(const Parameters& p, double phi, double T, double gd, ShearModel m) {
  return (shear_production(p, phi, T, gd, m) - shear_dissipation(p, phi, T, gd, m)) / (1.5 * p.rho_s * phi);
}
double shear_stress(const Parameters& p, double phi, double T, double gd, ShearModel m) {
  return m == ShearModel::cohesive ? closures::cohesive_shear_stress(phi, T, gd, p)
                                   : closures::shear_viscosity(phi, T, p) * gd;
}
double particle_pressure(const Parameters& p, double phi, double T, ShearModel m) {
  return m == ShearModel::cohesive ? closures::cohesive_pressure(phi, T, p) : closures::pressure(phi, T, p);
}
double balance_residual(const Parameters& p, double phi, double T, double gd, ShearModel m) {
  const double P = shear_production(p, phi, T, gd, m);
  const double D = shear_dissipation(p, phi, T, gd, m);
  constexpr double tiny = std::numeric_limits<double>::min();
  return std::log(std::max(P, tiny)) - std::log(std::max(D, tiny));
}

namespace {

// Root functions for the kinks of the shear balance: the mu_s min() switch, the J_coll min()
// switch and (cohesive) the e_coh clamp. Scaled to O(1).
void kink_functions(const Parameters& p, double phi, double T, ShearModel m, double* g) {
  const double mg = closures::shear_viscosity_gravitational(phi, T, p);
  const double mc = closures::shear_viscosity_collisional(phi, T, p);
  g[0] = mg + mc > 0.0 ? (mg - mc) / (mg + mc) : 1.0;
  const double e = m == ShearModel::cohesive ? closures::cohesive_restitution(T, p) : closures::effective_restitution(p);
  const double Jg = closures::dissipation_gravitational(phi, T, e, p);
  const double Jc = closures::dissipation_collisional(phi, T, 0.0, e, p);
  g[1] = Jg + Jc > 0.0 ? (Jg - Jc) / (Jg + Jc) : 1.0;
  if (m == ShearModel::cohesive && closures::cohesive_force_max(p) > 0.0) {
    const double ee = closures::effective_restitution(p);
    const double Tc = p.alpha_e * closures::cohesive_force_max(p) * p.d / (closures::particle_mass(p) * ee * ee);
    g[2] = T / Tc - 1.0;
  } else {
    g[2] = 1.0;
  }
}

}  // namespace

SteadyState steady_by_cvode(const Parameters& p, double phi, double gd, ShearModel m, double T0,
                            const SteadyOptions& opts) {
  const bool logT = opts.form == TForm::log_T;
  const TemperatureVariable var{opts.form};
  auto temperature = [var](double y) { return var.T(y); };
  auto f_lnT = [&](double lnT) { const double T = std::exp(lnT); return shear_dTdt(p, phi, T, gd, m) / T; };
  Context ctx;
  Cvode cv(ctx, var.rhs([&](double T) { return shear_dTdt(p, phi, T, gd, m); }), 0.0, {var.y(T0)},
           var.options(opts.rtol, opts.atol));
  if (opts.locate_kinks)
    cv.set_roots(3, [&](double, const double* y, double* g) { kink_functions(p, phi, temperature(y[0]), m, g); });

  // Relaxation time scale guess from the initial state, then geometric output times.
  const double f0 = std::abs(f_lnT(std::log(T0)));
  double t_out = f0 > 0.0 ? 1e-3 / f0 : 1e-9;
  SteadyState ss;
  for (int k = 0; k < 400 && t_out <= opts.t_max; ++k, t_out *= 2.0) {
    const RunResult r = run_with_events(cv, {t_out}, {});
    ss.flag = r.flag;
    ss.n_kinks += static_cast<long>(r.events.size());
    if (r.flag < 0) break;
    const double lnT = logT ? cv.y()[0] : std::log(cv.y()[0]);
    // Newton distance to the steady state in ln T: |f / f'| with a centred difference.
    const double h = 1e-6;
    const double f = f_lnT(lnT);
    const double fp = (f_lnT(lnT + h) - f_lnT(lnT - h)) / (2.0 * h);
    ss.T = std::exp(lnT);
    ss.t = cv.t();
    if (f == 0.0 || (fp < 0.0 && std::abs(f / fp) < opts.newton_distance_tol)) {
      ss.converged = true;
      break;
    }
  }
  ss.stats = cv.stats();
  return ss;
}

BalanceRoot steady_by_kinsol(const Parameters& p, double phi, double gd, ShearModel m, double T_guess) {
  Context ctx;
  Residual F = [&](const double* u, double* out) { out[0] = balance_residual(p, phi, std::exp(u[0]), gd, m); };
  KinsolOptions ko;
  const KinsolResult kr = kinsol_solve(ctx, F, {std::log(T_guess)}, ko);
  BalanceRoot r;
  r.kinsol_flag = kr.flag;
  r.fnorm = kr.fnorm;
  r.stats = kr.stats;
  r.T = std::exp(kr.u.empty() ? std::log(T_guess) : kr.u[0]);
  const double h = 1e-6;
  const double lnT = std::log(r.T);
  r.stable = balance_residual(p, phi, std::exp(lnT + h), gd, m) < balance_residual(p, phi, std::exp(lnT - h), gd, m);
  return r;
}

std::vector<BalanceRoot> balance_roots(const Parameters& p, double phi, double gd, ShearModel m, double T_lo,
                                       double T_hi, int n_per_decade) {
  std::vector<BalanceRoot> roots;
  const double a = std::log(T_lo), b = std::log(T_hi);
  const int n = std::max(2, static_cast<int>(std::ceil((b - a) / std::log(10.0) * n_per_decade)));
  auto F = [&](double lnT) { return balance_residual(p, phi, std::exp(lnT), gd, m); };
  double x0 = a, f0 = F(a);
  for (int i = 1; i <= n; ++i) {
    const double x1 = a + (b - a) * i / n;
    const double f1 = F(x1);
    if ((f0 < 0.0) != (f1 < 0.0)) {
      BalanceRoot r = steady_by_kinsol(p, phi, gd, m, std::exp(0.5 * (x0 + x1)));
      const double lr = std::log(r.T);
      if (!(r.kinsol_flag >= 0 && lr >= x0 - 1e-12 && lr <= x1 + 1e-12)) {
        // KINSOL left the bracket (or failed): bisection in ln T, kept as the answer.
        double lo = x0, hi = x1, flo = f0;
        for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++it) {
          const double mid = 0.5 * (lo + hi);
          const double fm = F(mid);
          if ((fm < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = fm;
          } else {
            hi = mid;
          }
        }
        r.T = std::exp(0.5 * (lo + hi));
        r.kinsol_flag = -100;  // marks the bisection fallback
        r.stable = f0 > 0.0;
      }
      roots.push_back(r);
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

}  // namespace cgcm::ode
