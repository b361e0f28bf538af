#include "figures/fit/fitter.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

#include "figures/fit/students_t.hpp"

namespace cgcm::fit::detail {

double jam_margin() {
  static const double m = cc::Parameters{}.jamming_margin;
  return m;
}

double Current::get(const std::string& name) const {
  const Coefficient& k = coefficient(name);
  return k.member ? c.*(k.member) : alpha_J0;
}

void Current::set(const std::string& name, double v) {
  const Coefficient& k = coefficient(name);
  (k.member ? c.*(k.member) : alpha_J0) = v;
}

std::string Current::inputs(const std::vector<std::string>& names) const {
  std::string s = "inputs:";
  bool first = true;
  for (const std::string& n : names) {
    const auto it = fitted.find(n);
    const bool fit = it != fitted.end() && it->second;
    s += fmt::format("{} {} = {:.5g} ({})", first ? "" : ",", n, get(n), fit ? "fitted" : "PUBLISHED: not determined");
    first = false;
  }
  return s;
}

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
  p.jamming_margin = jam_margin();
  p.cohesive_pte_form = cc::CohesivePteForm::table2;
  return p;
}

std::string skipped_note(const PointSet& ps) {
  if (ps.skipped() == 0) return {};
  return fmt::format("skipped {} rows ({} with NaN/non-positive se, {} with a non-finite value)", ps.skipped(),
                     ps.skipped_se, ps.skipped_value);
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const auto& p : parts) {
    if (p.empty()) continue;
    s += (s.empty() ? "" : sep) + p;
  }
  return s;
}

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

namespace {
CoefficientFit skeleton(const Coefficient& s, const PointSet& ps) {
  CoefficientFit c;
  c.name = s.name;
  c.group = s.group;
  c.equation = s.equation;
  c.published = s.published();
  c.source = ps.source;
  c.skipped = ps.skipped();
  return c;
}
}  // namespace

CoefficientFit not_determined(const Coefficient& s, const PointSet& ps, std::string reason, std::string notes) {
  CoefficientFit c = skeleton(s, ps);
  c.reason = std::move(reason);
  c.notes = join({std::move(notes), skipped_note(ps)});
  return c;
}

CoefficientFit from_result(const Coefficient& s, const PointSet& ps, const LeastSquaresResult& r, Eigen::Index j,
                           std::size_t runs, double level, std::string notes, double scale, double offset) {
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

Vectors vectors(const std::vector<Point>& pts) {
  Vectors v{Eigen::VectorXd(static_cast<Eigen::Index>(pts.size())), Eigen::VectorXd(static_cast<Eigen::Index>(pts.size()))};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    v.y[static_cast<Eigen::Index>(i)] = pts[i].y;
    v.se[static_cast<Eigen::Index>(i)] = pts[i].se;
  }
  return v;
}

// ---- the chain (order of figures/fit/README.md, "The fits"; each group's inputs are the
//      coefficients of earlier groups its models use)

const std::vector<Fitter::Group>& Fitter::groups() {
  static const std::vector<Group> g = {
      {&Fitter::fit_g0, {}},
      {&Fitter::fit_mu_b, {"phi_c", "alpha_g0"}},
      {&Fitter::fit_mu_s, {"phi_c", "alpha_g0"}},
      {&Fitter::fit_J, {"phi_c", "alpha_g0"}},
      {&Fitter::fit_coh_pressure, {"phi_c", "alpha_g0"}},
      {&Fitter::fit_yield, {"phi_c", "alpha_g0", "alpha_mus_g", "alpha_0"}},
      {&Fitter::fit_e_coh,
       {"phi_c", "alpha_g0", "alpha_Jg", "alpha_J0", "f_phi_c3", "f_phi_c2", "f_phi_c1", "f_phi_c0", "alpha_w"}}};
  return g;
}

namespace {
// Position of a coefficient in table2_coefficients(), the index of the joint covariance Sigma.
Eigen::Index position(const std::string& name) {
  const auto& all = table2_coefficients();
  return static_cast<Eigen::Index>(
      std::find_if(all.begin(), all.end(), [&](const Coefficient& c) { return name == c.name; }) - all.begin());
}
}  // namespace

void Fitter::refit() {
  buf_.clear();
  buf_blocks_.clear();
  (this->*(group_->fn))();
}

void Fitter::run() {
  const auto nc = static_cast<Eigen::Index>(table2_coefficients().size());
  Eigen::MatrixXd Sigma = Eigen::MatrixXd::Zero(nc, nc);  // joint covariance of everything fitted so far
  for (const Group& g : groups()) {
    group_ = &g;
    refit();
    std::vector<CoefficientFit> own = buf_;
    propagate(own, buf_cov(), Sigma);
    for (const auto& c : own) {
      if (c.determined) cur_.set(c.name, c.value);
      rep_.coefficients.push_back(c);
    }
  }
  group_ = nullptr;
}

// G_ku = d value_k / d input_u by central differences of the whole group fit at +-0.1 se_u.
Eigen::MatrixXd Fitter::input_sensitivity(const std::vector<CoefficientFit>& own, const std::vector<std::string>& U,
                                          const Eigen::MatrixXd& Sigma, bool& propagated) {
  const auto k = static_cast<Eigen::Index>(own.size()), nu = static_cast<Eigen::Index>(U.size());
  Eigen::MatrixXd Gm = Eigen::MatrixXd::Zero(k, nu);
  for (Eigen::Index j = 0; j < nu; ++j) {
    const std::string& u = U[static_cast<std::size_t>(j)];
    const Eigen::Index ui = position(u);
    const double h = 0.1 * std::sqrt(Sigma(ui, ui));
    if (!(h > 0.0)) continue;  // an input known exactly adds nothing
    const Current saved = cur_;
    std::vector<double> vp(static_cast<std::size_t>(k)), vm(static_cast<std::size_t>(k));
    for (int sgn : {1, -1}) {
      cur_.set(u, saved.get(u) + sgn * h);
      refit();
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
  return Gm;
}

// Inputs fitted before, with their joint covariance Sigma_UU: a two-step estimator with
// independent data gives Sigma_kk = C_k + G Sigma_UU G^T and Sigma_kU = G Sigma_UU; both go
// into Sigma for later groups, and the se of `own` become sqrt(diag Sigma_kk).
void Fitter::propagate(std::vector<CoefficientFit>& own, const Eigen::MatrixXd& C, Eigen::MatrixXd& Sigma) {
  std::vector<std::string> U;
  for (const auto& u : group_->inputs) {
    if (cur_.fitted[u]) U.push_back(u);
  }
  const auto k = static_cast<Eigen::Index>(own.size()), nu = static_cast<Eigen::Index>(U.size());
  bool propagated = true;
  const Eigen::MatrixXd Gm = input_sensitivity(own, U, Sigma, propagated);
  Eigen::MatrixXd SUU(nu, nu);
  for (Eigen::Index a = 0; a < nu; ++a) {
    for (Eigen::Index b = 0; b < nu; ++b) {
      SUU(a, b) = Sigma(position(U[static_cast<std::size_t>(a)]), position(U[static_cast<std::size_t>(b)]));
    }
  }
  const Eigen::MatrixXd Skk = C + Gm * SUU * Gm.transpose(), SkU = Gm * SUU;
  std::string input_list;
  for (const auto& u : U) input_list += (input_list.empty() ? "" : ", ") + u;
  for (Eigen::Index i = 0; i < k; ++i) {
    CoefficientFit& c = own[static_cast<std::size_t>(i)];
    cur_.fitted[c.name] = c.determined;
    if (!c.determined) continue;
    const Eigen::Index ci = position(c.name);
    for (Eigen::Index i2 = 0; i2 < k; ++i2) {
      if (own[static_cast<std::size_t>(i2)].determined) Sigma(ci, position(own[static_cast<std::size_t>(i2)].name)) = Skk(i, i2);
    }
    for (Eigen::Index j = 0; j < nu; ++j) {
      const Eigen::Index uj = position(U[static_cast<std::size_t>(j)]);
      Sigma(ci, uj) = Sigma(uj, ci) = SkU(i, j);
    }
    if (nu > 0) {
      const double own_se = c.se;
      set_se(c, std::sqrt(Skk(i, i)));
      c.notes = join({c.notes, fmt::format("se {:.3g} from this fit, {:.3g} with the uncertainty of {} propagated{}",
                                           own_se, c.se, input_list, propagated ? "" : " (partly: a re-fit failed)")});
    }
  }
}

void Fitter::set_se(CoefficientFit& c, double se) const {
  c.se = se;
  const double t = student_t_quantile_two_sided(opt_.level, static_cast<double>(std::max<std::size_t>(c.dof, 1)));
  c.ci_low = c.value - t * se;
  c.ci_high = c.value + t * se;
}

void Fitter::add(CoefficientFit c) {
  Eigen::MatrixXd b(1, 1);
  b(0, 0) = c.determined ? c.se * c.se : 0.0;
  buf_.push_back(std::move(c));
  buf_blocks_.push_back(b);
}

void Fitter::add_joint(std::vector<CoefficientFit> cs, const LeastSquaresResult& r) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(cs.size()), static_cast<Eigen::Index>(cs.size()));
  if (r.determined) b = r.covariance;
  for (auto& c : cs) buf_.push_back(std::move(c));
  buf_blocks_.push_back(b);
}

Eigen::MatrixXd Fitter::buf_cov() {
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

}  // namespace cgcm::fit::detail
