// The cohesive groups of the Table 2 fits (figures/fit/README.md, "The fits"): cohesive
// pressure (eqs. 3.26-3.28), yield stress (eqs. 3.29-3.32) and the cohesive PTE balance (eq.
// 3.33, Table 2 form), each a joint Levenberg-Marquardt fit from the published values.
// Members of detail::Fitter (fitter.hpp).
#include <algorithm>
#include <cmath>
#include <exception>
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "closures/non_cohesive.hpp"
#include "figures/fit/fitter.hpp"

namespace cgcm::fit::detail {

std::vector<const Coefficient*> Fitter::specs(std::initializer_list<const char*> names) {
  std::vector<const Coefficient*> out;
  for (const char* n : names) out.push_back(&coefficient(n));
  return out;
}
// Generic nonlinear fit of a cohesive group: spec per parameter, model per point.
void Fitter::nonlinear_group(const NonlinearGroup& g, const PointSet& ps, const std::vector<Point>& pts,
                             const PointModel& point_model, const std::string& extra_note) {
  const Eigen::Index np = static_cast<Eigen::Index>(g.specs.size());
  if (const std::string why = no_data_reason(ps, true); !why.empty() || pts.empty()) {
    for (Eigen::Index j = 0; j < np; ++j) {
      add(not_determined(*g.specs[static_cast<std::size_t>(j)], ps, why.empty() ? "no bin inside the model's domain" : why,
                         extra_note));
    }
    return;
  }
  std::vector<cc::Parameters> base;
  for (const auto& p : pts) base.push_back(params(p));
  const Vectors v = vectors(pts);
  auto model = [&](const Eigen::VectorXd& th, Eigen::VectorXd& pred) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cc::Parameters P = base[i];
      for (Eigen::Index j = 0; j < np; ++j) P.*(g.specs[static_cast<std::size_t>(j)]->member) = th[j];
      double out = 0.0;
      try {  // a trial step outside a closure's domain (e.g. f_phi < 0: W of x < -1/e) is a rejected step
        if (!point_model(th, pts[i], P, out)) return false;
      } catch (const std::exception&) {
        return false;
      }
      pred[static_cast<Eigen::Index>(i)] = out;
    }
    return true;
  };
  Eigen::VectorXd start(np);
  for (Eigen::Index j = 0; j < np; ++j) start[j] = g.specs[static_cast<std::size_t>(j)]->published();
  LevenbergMarquardtOptions lm;
  lm.req = opt_.req;
  const LeastSquaresResult r = levenberg_marquardt(model, v.y, v.se, start, g.scale, lm);
  const std::string note = join({fmt::format("Levenberg-Marquardt from the published values, {} iterations", r.iterations),
                                 extra_note});
  std::vector<CoefficientFit> cs;
  for (Eigen::Index j = 0; j < np; ++j) {
    cs.push_back(from_result(*g.specs[static_cast<std::size_t>(j)], ps, r, j, distinct_runs(pts), opt_.level, note));
  }
  add_joint(std::move(cs), r);
}

// ---- cohesive pressure p = rho_s H T - alpha_coh1 F/d^2 phi^2 (+ alpha_coh2 F/d^2 (phi - phi_a)^2/(phi_c - phi)), eq. (3.28)
void Fitter::fit_coh_pressure() {
  const NonlinearGroup g{specs({"alpha_coh1", "alpha_coh2", "phi_a"}), Eigen::Vector3d(1e-3, 1e-3, 0.05)};
  const PointSet ps = collect_points(in_, true, "pressure.csv", "p", "p_se");
  std::vector<Point> pts;
  std::size_t jammed = 0;
  for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin() ? pts.push_back(p) : void(++jammed));
  const double phi_c = cur_.c.phi_c;
  nonlinear_group(g, ps, pts,
                  [phi_c](const Eigen::VectorXd& th, const Point& p, const cc::Parameters& P, double& out) {
                    if (!(th[2] > 0.0 && th[2] < phi_c)) return false;
                    out = cc::cohesive_pressure(p.phi, p.T, P);
                    return std::isfinite(out);
                  },
                  join({jammed ? fmt::format("{} bins with phi >= phi_c left out", jammed) : std::string{},
                        inputs_note()}));
}

// ---- yield stress: mu_s = mu_s^* + tau_y W(x)/x / gammadot, tau_y = f_phi F/((phi_c - phi) d^2),
//      x = alpha_w rho_s T / tau_y, eqs. (3.29)-(3.32)
void Fitter::fit_yield() {
  NonlinearGroup g{specs({"f_phi_c3", "f_phi_c2", "f_phi_c1", "f_phi_c0", "alpha_w"}), Eigen::VectorXd(5)};
  for (Eigen::Index j = 0; j < 5; ++j) g.scale[j] = std::abs(g.specs[static_cast<std::size_t>(j)]->published());
  const PointSet ps = collect_points(in_, true, "shear_viscosity.csv", "mu_s", "mu_s_se", true);
  std::vector<Point> pts;
  std::size_t jammed = 0;
  for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin() ? pts.push_back(p) : void(++jammed));
  nonlinear_group(g, ps, pts,
                  [](const Eigen::VectorXd& th, const Point& p, const cc::Parameters& P, double& out) {
                    if (!(th[4] > 0.0)) return false;
                    out = cc::cohesive_shear_viscosity(p.phi, p.T, p.gamma_dot, P);
                    return std::isfinite(out);
                  },
                  join({jammed ? fmt::format("{} bins with phi >= phi_c left out", jammed) : std::string{},
                        "f_phi(phi) = phi (c3 phi^3 + c2 phi^2 + c1 phi + c0)",
                        inputs_note()}));
}

// ---- cohesive PTE balance (Table 2 form, errata #5): J at div u_s = 0 =
//      min(alpha_Jg J_g|1(e_coh), alpha_J0 J_0(e_coh)) + alpha_coh3 tau_y W(x)/x sqrt(T)/d, e_coh eq. (3.33)
void Fitter::fit_e_coh() {
  const NonlinearGroup g{specs({"alpha_e", "alpha_coh3"}), Eigen::Vector2d(1e-7, 1.0)};
  const PointSet ps = collect_points(in_, true, "pte_balance.csv", "J_intercept", "J_intercept_se");
  std::vector<Point> pts;
  std::size_t jammed = 0;
  for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin() && p.phi > 0.0 ? pts.push_back(p) : void(++jammed));
  const double aJ0 = cur_.alpha_J0;
  nonlinear_group(g, ps, pts,
                  [aJ0](const Eigen::VectorXd& th, const Point& p, const cc::Parameters& P, double& out) {
                    const double e = cc::cohesive_restitution(p.T, P);
                    const double Jg = cc::dissipation_gravitational(p.phi, p.T, e, P);
                    const double J0 = aJ0 * cc::dissipation_J0(p.phi, p.T, e, P);
                    const double yield = cc::cohesive_excess_shear_stress(p.phi, p.T, P);
                    out = std::min(Jg, J0) + th[1] * yield * std::sqrt(p.T) / P.d;
                    return std::isfinite(out);
                  },
                  join({jammed ? fmt::format("{} bins with phi = 0 or phi >= phi_c left out", jammed) : std::string{},
                        inputs_note()}));
}

}  // namespace cgcm::fit::detail
