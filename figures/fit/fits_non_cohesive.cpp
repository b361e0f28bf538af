// The non-cohesive groups of the Table 2 fits (figures/fit/README.md, "The fits"): g0 (eqs.
// 3.4-3.6), mu_b (eq. 3.8), mu_s (eqs. 3.10-3.13, two branches) and J (eqs. 3.15, 3.19,
// 3.21-3.23, two branches and the J_u slope). Members of detail::Fitter (fitter.hpp).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

#include "closures/non_cohesive.hpp"
#include "figures/fit/fitter.hpp"

namespace cgcm::fit::detail {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// ---- g0: phi_c, alpha_g0 from p/(rho_s T) = H(phi) = phi [1 + 4 eta phi g0], eqs. (3.4)-(3.6)
void Fitter::fit_g0() {
  const Coefficient &s_phic = coefficient("phi_c"), &s_ag0 = coefficient("alpha_g0");
  const PointSet ps = collect_points(in_, false, "pressure.csv", "p_over_rho_s_T", "p_over_rho_s_T_se");
  if (const std::string why = no_data_reason(ps, false); !why.empty()) {
    add(not_determined(s_phic, ps, why));
    add(not_determined(s_ag0, ps, why));
    return;
  }
  const auto& pts = ps.points;
  double phi_max = 0.0;
  std::vector<cc::Parameters> base;
  for (const auto& p : pts) {
    phi_max = std::max(phi_max, p.phi);
    base.push_back(params(p));
  }
  const Vectors v = vectors(pts);
  auto model = [&](const Eigen::VectorXd& th, Eigen::VectorXd& pred) {
    if (!(th[0] > phi_max + jam_margin()) || !(th[0] < 1.0)) return false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cc::Parameters P = base[i];
      P.phi_c = th[0];
      P.alpha_g0 = th[1];
      pred[static_cast<Eigen::Index>(i)] = cc::pressure_factor(pts[i].phi, P);
    }
    return true;
  };
  Eigen::VectorXd start(2), scale(2);
  start << std::max(s_phic.published(), std::min(phi_max + 0.02, 0.99)), s_ag0.published();
  scale << 0.05, 0.5;
  LevenbergMarquardtOptions lm;
  lm.req = opt_.req;
  const LeastSquaresResult r = levenberg_marquardt(model, v.y, v.se, start, scale, lm);
  const std::size_t runs = distinct_runs(pts);
  const std::string note = fmt::format("Levenberg-Marquardt, {} iterations; highest bin phi = {:.4g}", r.iterations, phi_max);
  add_joint({from_result(s_phic, ps, r, 0, runs, opt_.level, note), from_result(s_ag0, ps, r, 1, runs, opt_.level, note)},
            r);
}

// ---- mu_b: slope of (1/3) tr sigma vs -div u_s = alpha_mub eta 8/(3 sqrt pi) phi^2 g0 rho_s d sqrt(T), eq. (3.8)
void Fitter::fit_mu_b() {
  struct Side {
    const Coefficient& spec;
    const char* prefix;
    double div;
  };
  const Side sides[] = {{coefficient("alpha_mub_com"), "compaction", -1.0},
                        {coefficient("alpha_mub_dil"), "dilation", 1.0}};
  for (const Side& sd : sides) {
    const PointSet ps = collect_points(in_, false, "bulk_viscosity.csv", std::string(sd.prefix) + "_slope",
                                       std::string(sd.prefix) + "_slope_se");
    if (const std::string why = no_data_reason(ps, false); !why.empty()) {
      add(not_determined(sd.spec, ps, why));
      continue;
    }
    const auto& pts = ps.points;
    const Vectors v = vectors(pts);
    Eigen::MatrixXd X(v.y.size(), 1);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cc::Parameters P = params(pts[i]);
      P.*(sd.spec.member) = 1.0;
      X(static_cast<Eigen::Index>(i), 0) = cc::bulk_viscosity(pts[i].phi, pts[i].T, sd.div, P);
    }
    const LeastSquaresResult r = weighted_linear_least_squares(X, v.y, v.se, opt_.req);
    add(from_result(sd.spec, ps, r, 0, distinct_runs(pts), opt_.level,
                    "linear weighted least squares; " + inputs_note()));
  }
}

Fitter::TwoBranch Fitter::two_branch(const PointSet& ps, const std::function<std::pair<double, double>(const Point&)>& shapes) const {
  TwoBranch tb;
  std::vector<double> y, se, f, h;
  for (const auto& p : ps.points) {
    const auto [fi, hi] = shapes(p);
    if (!(std::isfinite(fi) && fi > 0.0 && std::isfinite(hi) && hi > 0.0)) {
      ++tb.outside;
      continue;
    }
    tb.pts.push_back(p);
    y.push_back(p.y);
    se.push_back(p.se);
    f.push_back(fi);
    h.push_back(hi);
  }
  tb.fit = fit_min_of_two(y, se, f, h, opt_.req);
  return tb;
}
std::vector<Point> Fitter::branch_points(const TwoBranch& tb, Branch b) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < tb.pts.size(); ++i) {
    if (tb.fit.branch[i] == b) out.push_back(tb.pts[i]);
  }
  return out;
}
std::string Fitter::regime_note(const TwoBranch& tb, const char* first, const char* second) {
  std::string s = fmt::format("regime split: {} {} bins, {} {} bins ({}{}); chi2/dof of the min() model {:.3g}",
                              tb.fit.n_first, first, tb.fit.n_second, second,
                              tb.fit.fixed_point ? "fixed point" : "NO fixed point",
                              tb.fit.note.empty() ? "" : ": " + tb.fit.note,
                              tb.pts.size() > 2 ? tb.fit.chi2_min_model / static_cast<double>(tb.pts.size() - 2) : nan);
  if (tb.outside > 0) s += fmt::format("; {} bins outside the model's domain (g = 0 or phi = 0) left out", tb.outside);
  return s;
}

// ---- mu_s = min(alpha_mus_g g0 phi^2 rho_s T sqrt(d/g), (2 + alpha_0)/6 [...] rho_s d sqrt(T)), eqs. (3.10)-(3.13)
void Fitter::fit_mu_s() {
  const Coefficient &s_g = coefficient("alpha_mus_g"), &s_0 = coefficient("alpha_0");
  const PointSet ps = collect_points(in_, false, "shear_viscosity.csv", "mu_s", "mu_s_se");
  if (const std::string why = no_data_reason(ps, false); !why.empty()) {
    add(not_determined(s_g, ps, why));
    add(not_determined(s_0, ps, why));
    return;
  }
  const TwoBranch tb = two_branch(ps, [&](const Point& p) {
    cc::Parameters P = params(p);
    P.alpha_mus_g = 1.0;
    P.alpha_0 = 4.0;  // (2 + alpha_0)/6 = 1
    return std::pair{cc::shear_viscosity_gravitational(p.phi, p.T, P), cc::shear_viscosity_collisional(p.phi, p.T, P)};
  });
  const std::string note = join({regime_note(tb, "low-T (gravitational)", "high-T (collisional)"),
                                 inputs_note()});
  CoefficientFit a = from_result(s_g, ps, tb.fit.first, 0, distinct_runs(branch_points(tb, Branch::first)),
                                 opt_.level, "low-T branch mu_s,g; " + note);
  if (!a.determined) a.reason = "low-T (gravitational) branch: " + a.reason;
  add(a);
  // b = (2 + alpha_0)/6  ->  alpha_0 = 6 b - 2
  CoefficientFit b = from_result(s_0, ps, tb.fit.second, 0, distinct_runs(branch_points(tb, Branch::second)),
                                 opt_.level, "high-T branch mu_s,c, alpha_0 = 6 b - 2 with b = (2 + alpha_0)/6; " + note,
                                 6.0, -2.0);
  if (!b.determined) b.reason = "high-T (collisional) branch: " + b.reason;
  add(b);
}

// ---- J at div u_s = 0 (intercept J_0 of pte_balance.csv) = min(alpha_Jg J_g|1, alpha_J0 J_0), eqs. (3.15), (3.21)-(3.23);
//      J_u (slope) = alpha_Ju (-3 (1 - e_eff^2) phi^2 rho_s g0 T), eq. (3.19), over the collisional bins.
void Fitter::fit_J() {
  const Coefficient &s_g = coefficient("alpha_Jg"), &s_0 = coefficient("alpha_J0"), &s_u = coefficient("alpha_Ju");
  const PointSet ps = collect_points(in_, false, "pte_balance.csv", "J_intercept", "J_intercept_se");
  const PointSet pu = collect_points(in_, false, "pte_balance.csv", "J_slope", "J_slope_se");
  if (const std::string why = no_data_reason(ps, false); !why.empty()) {
    for (const Coefficient* s : {&s_g, &s_0}) {
      add(not_determined(*s, ps, why));
    }
    add(not_determined(s_u, pu, "no collisional bins: " + why));
    return;
  }
  const TwoBranch tb = two_branch(ps, [&](const Point& p) {
    cc::Parameters P = params(p);
    P.alpha_Jg = 1.0;
    const double e = cc::effective_restitution(P);
    return std::pair{cc::dissipation_gravitational(p.phi, p.T, e, P), cc::dissipation_J0(p.phi, p.T, e, P)};
  });
  const std::string note = join({regime_note(tb, "low-T (gravitational)", "high-T (collisional)"),
                                 inputs_note()});
  CoefficientFit a = from_result(s_g, ps, tb.fit.first, 0, distinct_runs(branch_points(tb, Branch::first)),
                                 opt_.level, "low-T branch J_coll,g; " + note);
  if (!a.determined) a.reason = "low-T (gravitational) branch: " + a.reason;
  add(a);
  CoefficientFit b = from_result(s_0, ps, tb.fit.second, 0, distinct_runs(branch_points(tb, Branch::second)),
                                 opt_.level, "high-T branch J_0 = alpha_J0 x eq. (3.15); " + note);
  if (!b.determined) b.reason = "high-T (collisional) branch: " + b.reason;
  add(b);

  fit_J_slope(tb, a, b);
}

// alpha_Ju over the rows of the collisional branch of the J_0 fit, by a margin away from the crossover
void Fitter::fit_J_slope(const TwoBranch& tb, const CoefficientFit& a, const CoefficientFit& b) {
  const Coefficient& s_u = coefficient("alpha_Ju");
  const PointSet pu = collect_points(in_, false, "pte_balance.csv", "J_slope", "J_slope_se");
  const double aJg = a.determined ? a.value : HUGE_VAL, aJ0 = b.determined ? b.value : nan;
  std::set<std::pair<std::size_t, std::size_t>> collisional;
  std::size_t near_crossover = 0;
  for (std::size_t i = 0; i < tb.pts.size(); ++i) {
    if (tb.fit.branch[i] != Branch::second) continue;
    const Point& p = tb.pts[i];
    cc::Parameters P = params(p);
    const double e = cc::effective_restitution(P);
    P.alpha_Jg = 1.0;
    if (aJ0 * cc::dissipation_J0(p.phi, p.T, e, P) * opt_.slope_margin <=
        aJg * cc::dissipation_gravitational(p.phi, p.T, e, P)) {
      collisional.insert({p.run, p.row});
    } else {
      ++near_crossover;
    }
  }
  std::vector<Point> pts;
  for (const auto& p : pu.points) {
    if (collisional.count({p.run, p.row})) pts.push_back(p);
  }
  const std::string unote = fmt::format("slope over the bins of the high-T (collisional) branch of the J_0 fit with "
                                        "alpha_J0 J_0 x {:g} <= alpha_Jg J_g ({} of {}; {} nearer the crossover left "
                                        "out), {} with a usable slope",
                                        opt_.slope_margin, collisional.size(), tb.fit.n_second, near_crossover,
                                        pts.size());
  if (pts.empty()) {
    add(not_determined(s_u, pu, "no bin of the high-T (collisional) branch has a usable J slope", unote));
    return;
  }
  const Vectors v = vectors(pts);
  Eigen::MatrixXd X(v.y.size(), 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    cc::Parameters P = params(pts[i]);
    P.alpha_Ju = 1.0;
    X(static_cast<Eigen::Index>(i), 0) = cc::dissipation_Ju(pts[i].phi, pts[i].T, cc::effective_restitution(P), P);
  }
  const LeastSquaresResult r = weighted_linear_least_squares(X, v.y, v.se, opt_.req);
  add(from_result(s_u, pu, r, 0, distinct_runs(pts), opt_.level,
                  join({unote, "linear weighted least squares", inputs_note()})));
}

}  // namespace cgcm::fit::detail
