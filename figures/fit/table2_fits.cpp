#include "figures/fit/table2_fits.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "closures/cohesive.hpp"
#include "closures/non_cohesive.hpp"
#include "figures/fit/coefficients.hpp"
#include "figures/fit/regimes.hpp"
#include "figures/fit/students_t.hpp"

namespace cgcm::fit {

namespace cc = cgcm::closures;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const double jam_margin = cc::Parameters{}.jamming_margin;  // the closures cap phi at phi_c - this

// The coefficients as far as fitted (published defaults until a fit determines them).
struct Current {
  cc::Parameters c;
  double alpha_J0 = coefficient("alpha_J0").published();  // prefactor of J_0 (eq. 3.15 has none)
  std::map<std::string, bool> fitted;
  [[nodiscard]] double get(const std::string& name) const {
    const Coefficient& k = coefficient(name);
    return k.member ? c.*(k.member) : alpha_J0;
  }
  void set(const std::string& name, double v) {
    const Coefficient& k = coefficient(name);
    (k.member ? c.*(k.member) : alpha_J0) = v;
  }
  // "inputs: phi_c = 0.61 (fitted), alpha_g0 = 0.58 (published; not determined)"
  [[nodiscard]] std::string inputs(std::initializer_list<const char*> names) const {
    std::string s = "inputs:";
    bool first = true;
    for (const char* n : names) {
      const auto it = fitted.find(n);
      const bool fit = it != fitted.end() && it->second;
      s += fmt::format("{} {} = {:.5g} ({})", first ? "" : ",", n, get(n), fit ? "fitted" : "PUBLISHED: not determined");
      first = false;
    }
    return s;
  }
};

cc::Parameters point_params(const RunInfo& run, double rho_s, const cc::Parameters& coeffs) {
  cc::Parameters p = coeffs;
  p.d = run.d;
  p.rho_s = rho_s;
  p.g = run.g;
  p.e_p = run.e_p;
  p.mu_p = run.mu_p;
  p.s_min = 1e-9;
  // F_coh^max = A d / (24 s_min^2) (eq. 3.25): the Hamaker constant that gives the run's F.
  p.hamaker = run.cohesive ? run.F_coh_max * 24.0 * p.s_min * p.s_min / run.d : 0.0;
  p.jamming_rule = cc::JammingRule::cap;
  p.jamming_margin = jam_margin;
  p.cohesive_pte_form = cc::CohesivePteForm::table2;
  return p;
}

std::string skipped_note(const PointSet& ps) {
  if (ps.skipped() == 0) return {};
  return fmt::format("skipped {} rows ({} with NaN/non-positive se, {} with a non-finite value)", ps.skipped(),
                     ps.skipped_se, ps.skipped_value);
}

std::string join(const std::vector<std::string>& parts, const char* sep = "; ") {
  std::string s;
  for (const auto& p : parts) {
    if (p.empty()) continue;
    s += (s.empty() ? "" : sep) + p;
  }
  return s;
}

// Why a point set cannot feed a fit at all (empty string: it can).
std::string no_data_reason(const PointSet& ps, bool cohesive) {
  if (ps.runs_selected == 0) {
    return cohesive ? "no cohesive run (Bo > 0) in the index" : "no non-cohesive run (Bo = 0) in the index";
  }
  if (ps.points.empty()) {
    std::vector<std::string> parts{fmt::format("no usable bin in {} run(s)", ps.runs_selected)};
    parts.push_back(skipped_note(ps));
    for (const auto& p : ps.problems) parts.push_back(p);
    return join(parts);
  }
  return {};
}

std::size_t distinct_runs(const std::vector<Point>& pts) {
  std::set<std::size_t> r;
  for (const auto& p : pts) r.insert(p.run);
  return r.size();
}

using Spec = Coefficient;

CoefficientFit skeleton(const Spec& s, const PointSet& ps) {
  CoefficientFit c;
  c.name = s.name;
  c.group = s.group;
  c.equation = s.equation;
  c.published = s.published();
  c.source = ps.source;
  c.skipped = ps.skipped();
  return c;
}

CoefficientFit not_determined(const Spec& s, const PointSet& ps, std::string reason, std::string notes = {}) {
  CoefficientFit c = skeleton(s, ps);
  c.reason = std::move(reason);
  c.notes = join({std::move(notes), skipped_note(ps)});
  return c;
}

// Coefficient j of r, reported as value = scale * theta_j + offset.
CoefficientFit from_result(const Spec& s, const PointSet& ps, const LeastSquaresResult& r, Eigen::Index j,
                           std::size_t runs, double level, std::string notes, double scale = 1.0, double offset = 0.0) {
  CoefficientFit c = skeleton(s, ps);
  c.bins = r.n;
  c.runs = runs;
  c.dof = r.dof;
  c.chi2_dof = r.chi2_per_dof();
  c.notes = join({std::move(notes), skipped_note(ps)});
  if (!r.determined) {
    c.reason = r.reason;
    return c;
  }
  c.determined = true;
  c.value = scale * r.value[j] + offset;
  c.se = std::abs(scale) * r.se[j];
  c.se_scaled = r.se_scaled;
  const double t = student_t_quantile_two_sided(level, static_cast<double>(r.dof));
  c.ci_low = c.value - t * c.se;
  c.ci_high = c.value + t * c.se;
  return c;
}

struct Vectors {
  Eigen::VectorXd y, se;
};
Vectors vectors(const std::vector<Point>& pts) {
  Vectors v{Eigen::VectorXd(static_cast<Eigen::Index>(pts.size())), Eigen::VectorXd(static_cast<Eigen::Index>(pts.size()))};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    v.y[static_cast<Eigen::Index>(i)] = pts[i].y;
    v.se[static_cast<Eigen::Index>(i)] = pts[i].se;
  }
  return v;
}

class Fitter {
 public:
  Fitter(const FitInput& in, const FitOptions& opt, FitReport& rep) : in_(in), opt_(opt), rep_(rep) {}

  void run() {
    using Group = void (Fitter::*)();
    struct G {
      Group fn;
      std::vector<std::string> inputs;  // coefficients of earlier fits the model uses
    };
    const std::vector<G> groups = {
        {&Fitter::fit_g0, {}},
        {&Fitter::fit_mu_b, {"phi_c", "alpha_g0"}},
        {&Fitter::fit_mu_s, {"phi_c", "alpha_g0"}},
        {&Fitter::fit_J, {"phi_c", "alpha_g0"}},
        {&Fitter::fit_coh_pressure, {"phi_c", "alpha_g0"}},
        {&Fitter::fit_yield, {"phi_c", "alpha_g0", "alpha_mus_g", "alpha_0"}},
        {&Fitter::fit_e_coh,
         {"phi_c", "alpha_g0", "alpha_Jg", "alpha_J0", "f_phi_c3", "f_phi_c2", "f_phi_c1", "f_phi_c0", "alpha_w"}}};
    const auto names = coefficient_names();
    auto index = [&](const std::string& n) {
      return static_cast<Eigen::Index>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    Eigen::MatrixXd Sigma = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), static_cast<Eigen::Index>(names.size()));
    for (const G& g : groups) {
      buf_.clear();
      buf_blocks_.clear();
      (this->*g.fn)();
      std::vector<CoefficientFit> own = buf_;
      const Eigen::MatrixXd C = buf_cov();
      // Inputs fitted before, with their joint covariance: propagate (two-step estimator,
      // independent data): Sigma_kk = C_k + G Sigma_UU G^T, Sigma_kU = G Sigma_UU,
      // G_ku = d value_k / d input_u by central differences of the whole fit at +-0.1 se_u.
      std::vector<std::string> U;
      for (const auto& u : g.inputs) {
        if (cur_.fitted[u]) U.push_back(u);
      }
      const auto k = static_cast<Eigen::Index>(own.size()), nu = static_cast<Eigen::Index>(U.size());
      Eigen::MatrixXd Gm = Eigen::MatrixXd::Zero(k, nu);
      bool propagated = true;
      for (Eigen::Index j = 0; j < nu; ++j) {
        const Eigen::Index ui = index(U[static_cast<std::size_t>(j)]);
        const double h = 0.1 * std::sqrt(Sigma(ui, ui));
        if (!(h > 0.0)) continue;  // an input known exactly adds nothing
        const Current saved = cur_;
        std::vector<double> vp(static_cast<std::size_t>(k)), vm(static_cast<std::size_t>(k));
        for (int sgn : {1, -1}) {
          cur_.set(U[static_cast<std::size_t>(j)], saved.get(U[static_cast<std::size_t>(j)]) + sgn * h);
          buf_.clear();
          buf_blocks_.clear();
          (this->*g.fn)();
          for (Eigen::Index i = 0; i < k; ++i) (sgn > 0 ? vp : vm)[static_cast<std::size_t>(i)] = buf_[static_cast<std::size_t>(i)].value;
          cur_ = saved;
        }
        for (Eigen::Index i = 0; i < k; ++i) {
          if (!own[static_cast<std::size_t>(i)].determined) continue;
          const double d = (vp[static_cast<std::size_t>(i)] - vm[static_cast<std::size_t>(i)]) / (2.0 * h);
          if (std::isfinite(d)) {
            Gm(i, j) = d;
          } else {
            propagated = false;
          }
        }
      }
      Eigen::MatrixXd SUU(nu, nu);
      for (Eigen::Index a = 0; a < nu; ++a) {
        for (Eigen::Index b = 0; b < nu; ++b) {
          SUU(a, b) = Sigma(index(U[static_cast<std::size_t>(a)]), index(U[static_cast<std::size_t>(b)]));
        }
      }
      const Eigen::MatrixXd Skk = C + Gm * SUU * Gm.transpose(), SkU = Gm * SUU;
      std::string input_list;
      for (const auto& u : U) input_list += (input_list.empty() ? "" : ", ") + u;
      for (Eigen::Index i = 0; i < k; ++i) {
        CoefficientFit& c = own[static_cast<std::size_t>(i)];
        cur_.fitted[c.name] = c.determined;
        if (!c.determined) continue;
        const Eigen::Index ci = index(c.name);
        for (Eigen::Index i2 = 0; i2 < k; ++i2) {
          if (own[static_cast<std::size_t>(i2)].determined) Sigma(ci, index(own[static_cast<std::size_t>(i2)].name)) = Skk(i, i2);
        }
        for (Eigen::Index j = 0; j < nu; ++j) {
          const Eigen::Index uj = index(U[static_cast<std::size_t>(j)]);
          Sigma(ci, uj) = Sigma(uj, ci) = SkU(i, j);
        }
        if (nu > 0) {
          const double own_se = c.se;
          set_se(c, std::sqrt(Skk(i, i)));
          c.notes = join({c.notes, fmt::format("se {:.3g} from this fit, {:.3g} with the uncertainty of {} propagated{}",
                                               own_se, c.se, input_list, propagated ? "" : " (partly: a re-fit failed)")});
        }
      }
      for (const auto& c : own) {
        if (c.determined) cur_.set(c.name, c.value);
        rep_.coefficients.push_back(c);
      }
    }
  }

 private:
  const FitInput& in_;
  const FitOptions& opt_;
  FitReport& rep_;
  Current cur_;
  std::vector<CoefficientFit> buf_;            // the coefficients of the group being fitted
  std::vector<Eigen::MatrixXd> buf_blocks_;    // their own covariance, one block per add_block

  cc::Parameters params(const Point& p) const { return point_params(in_.runs[p.run], p.rho_s, cur_.c); }

  void set_se(CoefficientFit& c, double se) const {
    c.se = se;
    const double t = student_t_quantile_two_sided(opt_.level, static_cast<double>(std::max<std::size_t>(c.dof, 1)));
    c.ci_low = c.value - t * se;
    c.ci_high = c.value + t * se;
  }
  // A coefficient fitted on its own (its covariance block is se^2).
  void add(CoefficientFit c) {
    Eigen::MatrixXd b(1, 1);
    b(0, 0) = c.determined ? c.se * c.se : 0.0;
    buf_.push_back(std::move(c));
    buf_blocks_.push_back(b);
  }
  // Coefficients of one joint fit with covariance r.covariance.
  void add_joint(std::vector<CoefficientFit> cs, const LeastSquaresResult& r) {
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(cs.size()), static_cast<Eigen::Index>(cs.size()));
    if (r.determined) b = r.covariance;
    for (auto& c : cs) buf_.push_back(std::move(c));
    buf_blocks_.push_back(b);
  }
  Eigen::MatrixXd buf_cov() {
    const auto n = static_cast<Eigen::Index>(buf_.size());
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    Eigen::Index o = 0;
    for (const auto& b : buf_blocks_) {
      C.block(o, o, b.rows(), b.cols()) = b;
      o += b.rows();
    }
    buf_blocks_.clear();
    return C;
  }

  // ---- g0: phi_c, alpha_g0 from p/(rho_s T) = H(phi) = phi [1 + 4 eta phi g0], eqs. (3.4)-(3.6)
  void fit_g0() {
    const Spec &s_phic = coefficient("phi_c"), &s_ag0 = coefficient("alpha_g0");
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
      if (!(th[0] > phi_max + jam_margin) || !(th[0] < 1.0)) return false;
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
  void fit_mu_b() {
    struct Side {
      const Spec& spec;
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
                      "linear weighted least squares; " + cur_.inputs({"phi_c", "alpha_g0"})));
    }
  }

  // Two-branch fit y = min(a f, b h) over the points where both shapes are finite and > 0.
  struct TwoBranch {
    std::vector<Point> pts;
    MinOfTwoFit fit;
    std::size_t outside = 0;  // points where a shape is not finite/positive (e.g. g = 0, phi = 0)
  };
  TwoBranch two_branch(const PointSet& ps, const std::function<std::pair<double, double>(const Point&)>& shapes) const {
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
  static std::vector<Point> branch_points(const TwoBranch& tb, Branch b) {
    std::vector<Point> out;
    for (std::size_t i = 0; i < tb.pts.size(); ++i) {
      if (tb.fit.branch[i] == b) out.push_back(tb.pts[i]);
    }
    return out;
  }
  static std::string regime_note(const TwoBranch& tb, const char* first, const char* second) {
    std::string s = fmt::format("regime split: {} {} bins, {} {} bins ({}{}); chi2/dof of the min() model {:.3g}",
                                tb.fit.n_first, first, tb.fit.n_second, second,
                                tb.fit.fixed_point ? "fixed point" : "NO fixed point",
                                tb.fit.note.empty() ? "" : ": " + tb.fit.note,
                                tb.pts.size() > 2 ? tb.fit.chi2_min_model / static_cast<double>(tb.pts.size() - 2) : nan);
    if (tb.outside > 0) s += fmt::format("; {} bins outside the model's domain (g = 0 or phi = 0) left out", tb.outside);
    return s;
  }

  // ---- mu_s = min(alpha_mus_g g0 phi^2 rho_s T sqrt(d/g), (2 + alpha_0)/6 [...] rho_s d sqrt(T)), eqs. (3.10)-(3.13)
  void fit_mu_s() {
    const Spec &s_g = coefficient("alpha_mus_g"), &s_0 = coefficient("alpha_0");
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
                                   cur_.inputs({"phi_c", "alpha_g0"})});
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
  void fit_J() {
    const Spec &s_g = coefficient("alpha_Jg"), &s_0 = coefficient("alpha_J0"), &s_u = coefficient("alpha_Ju");
    const PointSet ps = collect_points(in_, false, "pte_balance.csv", "J_intercept", "J_intercept_se");
    const PointSet pu = collect_points(in_, false, "pte_balance.csv", "J_slope", "J_slope_se");
    if (const std::string why = no_data_reason(ps, false); !why.empty()) {
      for (const Spec* s : {&s_g, &s_0}) {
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
                                   cur_.inputs({"phi_c", "alpha_g0"})});
    CoefficientFit a = from_result(s_g, ps, tb.fit.first, 0, distinct_runs(branch_points(tb, Branch::first)),
                                   opt_.level, "low-T branch J_coll,g; " + note);
    if (!a.determined) a.reason = "low-T (gravitational) branch: " + a.reason;
    add(a);
    CoefficientFit b = from_result(s_0, ps, tb.fit.second, 0, distinct_runs(branch_points(tb, Branch::second)),
                                   opt_.level, "high-T branch J_0 = alpha_J0 x eq. (3.15); " + note);
    if (!b.determined) b.reason = "high-T (collisional) branch: " + b.reason;
    add(b);

    // alpha_Ju over the rows of the collisional branch, by a margin away from the crossover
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
                    join({unote, "linear weighted least squares", cur_.inputs({"phi_c", "alpha_g0"})})));
  }

  // Generic nonlinear fit of a cohesive group: spec per parameter, model per point.
  struct NonlinearGroup {
    std::vector<const Spec*> specs;  // each with its closures::Parameters member
    Eigen::VectorXd scale;
  };
  static std::vector<const Spec*> specs(std::initializer_list<const char*> names) {
    std::vector<const Spec*> out;
    for (const char* n : names) out.push_back(&coefficient(n));
    return out;
  }
  void nonlinear_group(const NonlinearGroup& g, const PointSet& ps, const std::vector<Point>& pts,
                       const std::function<bool(const Eigen::VectorXd&, const Point&, const cc::Parameters&, double&)>& point_model,
                       const std::string& extra_note) {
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
  void fit_coh_pressure() {
    const NonlinearGroup g{specs({"alpha_coh1", "alpha_coh2", "phi_a"}), Eigen::Vector3d(1e-3, 1e-3, 0.05)};
    const PointSet ps = collect_points(in_, true, "pressure.csv", "p", "p_se");
    std::vector<Point> pts;
    std::size_t jammed = 0;
    for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin ? pts.push_back(p) : void(++jammed));
    const double phi_c = cur_.c.phi_c;
    nonlinear_group(g, ps, pts,
                    [phi_c](const Eigen::VectorXd& th, const Point& p, const cc::Parameters& P, double& out) {
                      if (!(th[2] > 0.0 && th[2] < phi_c)) return false;
                      out = cc::cohesive_pressure(p.phi, p.T, P);
                      return std::isfinite(out);
                    },
                    join({jammed ? fmt::format("{} bins with phi >= phi_c left out", jammed) : std::string{},
                          cur_.inputs({"phi_c", "alpha_g0"})}));
  }

  // ---- yield stress: mu_s = mu_s^* + tau_y W(x)/x / gammadot, tau_y = f_phi F/((phi_c - phi) d^2),
  //      x = alpha_w rho_s T / tau_y, eqs. (3.29)-(3.32)
  void fit_yield() {
    NonlinearGroup g{specs({"f_phi_c3", "f_phi_c2", "f_phi_c1", "f_phi_c0", "alpha_w"}), Eigen::VectorXd(5)};
    for (Eigen::Index j = 0; j < 5; ++j) g.scale[j] = std::abs(g.specs[static_cast<std::size_t>(j)]->published());
    const PointSet ps = collect_points(in_, true, "shear_viscosity.csv", "mu_s", "mu_s_se", true);
    std::vector<Point> pts;
    std::size_t jammed = 0;
    for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin ? pts.push_back(p) : void(++jammed));
    nonlinear_group(g, ps, pts,
                    [](const Eigen::VectorXd& th, const Point& p, const cc::Parameters& P, double& out) {
                      if (!(th[4] > 0.0)) return false;
                      out = cc::cohesive_shear_viscosity(p.phi, p.T, p.gamma_dot, P);
                      return std::isfinite(out);
                    },
                    join({jammed ? fmt::format("{} bins with phi >= phi_c left out", jammed) : std::string{},
                          "f_phi(phi) = phi (c3 phi^3 + c2 phi^2 + c1 phi + c0)",
                          cur_.inputs({"phi_c", "alpha_g0", "alpha_mus_g", "alpha_0"})}));
  }

  // ---- cohesive PTE balance (Table 2 form, errata #5): J at div u_s = 0 =
  //      min(alpha_Jg J_g|1(e_coh), alpha_J0 J_0(e_coh)) + alpha_coh3 tau_y W(x)/x sqrt(T)/d, e_coh eq. (3.33)
  void fit_e_coh() {
    const NonlinearGroup g{specs({"alpha_e", "alpha_coh3"}), Eigen::Vector2d(1e-7, 1.0)};
    const PointSet ps = collect_points(in_, true, "pte_balance.csv", "J_intercept", "J_intercept_se");
    std::vector<Point> pts;
    std::size_t jammed = 0;
    for (const auto& p : ps.points) (p.phi < cur_.c.phi_c - jam_margin && p.phi > 0.0 ? pts.push_back(p) : void(++jammed));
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
                          cur_.inputs({"phi_c", "alpha_g0", "alpha_Jg", "alpha_J0", "f_phi_c3", "f_phi_c2",
                                       "f_phi_c1", "f_phi_c0", "alpha_w"})}));
  }
};

}  // namespace

const CoefficientFit& FitReport::at(const std::string& name) const {
  for (const auto& c : coefficients) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no coefficient '" + name + "' in the fit report");
}

const std::vector<std::string>& fit_groups() {
  static const std::vector<std::string> g{"g0", "mu_b", "mu_s", "J", "coh_pressure", "yield", "e_coh"};
  return g;
}

std::vector<std::string> coefficient_names() {
  std::vector<std::string> out;
  for (const Coefficient& c : table2_coefficients()) out.emplace_back(c.name);
  return out;
}

FitReport fit_table2(const FitInput& input, const FitOptions& options) {
  FitReport rep;
  rep.index_file = input.index_file;
  rep.profile = input.profile;
  rep.mesh_d = input.mesh_d;
  rep.level = options.level;
  for (const auto& r : input.runs) {
    (r.cohesive ? rep.runs_cohesive : rep.runs_non_cohesive)++;
    if (!r.problem.empty()) rep.notes.push_back(fmt::format("run '{}': {}", r.name, r.problem));
  }
  Fitter(input, options, rep).run();
  return rep;
}

}  // namespace cgcm::fit
