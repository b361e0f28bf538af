#pragma once
// The machinery of fit_table2 (internal to cgcm_fit): the coefficients fitted so far, the
// helpers that turn a LeastSquaresResult into CoefficientFit rows, and the Fitter that runs the
// seven groups in order and propagates the uncertainty of earlier coefficients into later ones
// (figures/fit/README.md, "Chained fits"). The group fits themselves: fits_non_cohesive.cpp
// (g0, mu_b, mu_s, J) and fits_cohesive.cpp (coh_pressure, yield, e_coh).
#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "closures/parameters.hpp"
#include "figures/fit/coefficients.hpp"
#include "figures/fit/fit_input.hpp"
#include "figures/fit/regimes.hpp"
#include "figures/fit/table2_fits.hpp"

namespace cgcm::fit::detail {

namespace cc = cgcm::closures;

// The closures cap phi at phi_c minus this (bins at or above it are left out of the fits).
[[nodiscard]] double jam_margin();

// The coefficients as far as fitted (published defaults until a fit determines them).
struct Current {
  cc::Parameters c;
  double alpha_J0 = coefficient("alpha_J0").published();  // prefactor of J_0 (eq. 3.15 has none)
  std::map<std::string, bool> fitted;
  [[nodiscard]] double get(const std::string& name) const;
  void set(const std::string& name, double v);
  // "inputs: phi_c = 0.61 (fitted), alpha_g0 = 0.58 (PUBLISHED: not determined)"
  [[nodiscard]] std::string inputs(const std::vector<std::string>& names) const;
};

// The closure parameters at one data point: the run's material and gravity, coefficients `coeffs`.
[[nodiscard]] cc::Parameters point_params(const RunInfo& run, double rho_s, const cc::Parameters& coeffs);

[[nodiscard]] std::string join(const std::vector<std::string>& parts, const char* sep = "; ");
[[nodiscard]] std::string skipped_note(const PointSet& ps);
// Why a point set cannot feed a fit at all (empty string: it can).
[[nodiscard]] std::string no_data_reason(const PointSet& ps, bool cohesive);
[[nodiscard]] std::size_t distinct_runs(const std::vector<Point>& pts);

[[nodiscard]] CoefficientFit not_determined(const Coefficient& s, const PointSet& ps, std::string reason,
                                            std::string notes = {});
// Coefficient j of r, reported as value = scale * theta_j + offset.
[[nodiscard]] CoefficientFit from_result(const Coefficient& s, const PointSet& ps, const LeastSquaresResult& r,
                                         Eigen::Index j, std::size_t runs, double level, std::string notes,
                                         double scale = 1.0, double offset = 0.0);

struct Vectors {
  Eigen::VectorXd y, se;
};
[[nodiscard]] Vectors vectors(const std::vector<Point>& pts);

class Fitter {
 public:
  Fitter(const FitInput& in, const FitOptions& opt, FitReport& rep) : in_(in), opt_(opt), rep_(rep) {}
  void run();

 private:
  using GroupFit = void (Fitter::*)();
  struct Group {
    GroupFit fn;
    std::vector<std::string> inputs;  // coefficients of earlier fits the model uses
  };
  [[nodiscard]] static const std::vector<Group>& groups();

  const FitInput& in_;
  const FitOptions& opt_;
  FitReport& rep_;
  Current cur_;
  const Group* group_ = nullptr;               // the group being fitted
  std::vector<CoefficientFit> buf_;            // the coefficients of the group being fitted
  std::vector<Eigen::MatrixXd> buf_blocks_;    // their own covariance, one block per add_block

  // fitter.cpp: the chain and the propagation of the inputs' uncertainty
  void refit();  // runs the current group into buf_ / buf_blocks_
  [[nodiscard]] Eigen::MatrixXd input_sensitivity(const std::vector<CoefficientFit>& own,
                                                  const std::vector<std::string>& U, const Eigen::MatrixXd& Sigma,
                                                  bool& propagated);
  void propagate(std::vector<CoefficientFit>& own, const Eigen::MatrixXd& C, Eigen::MatrixXd& Sigma);
  [[nodiscard]] cc::Parameters params(const Point& p) const { return point_params(in_.runs[p.run], p.rho_s, cur_.c); }
  [[nodiscard]] std::string inputs_note() const { return cur_.inputs(group_->inputs); }
  void set_se(CoefficientFit& c, double se) const;
  void add(CoefficientFit c);                                               // fitted on its own
  void add_joint(std::vector<CoefficientFit> cs, const LeastSquaresResult& r);  // one joint fit
  [[nodiscard]] Eigen::MatrixXd buf_cov();

  // fits_non_cohesive.cpp
  struct TwoBranch {  // y = min(a f, b h) over the points where both shapes are finite and > 0
    std::vector<Point> pts;
    MinOfTwoFit fit;
    std::size_t outside = 0;  // points where a shape is not finite/positive (e.g. g = 0, phi = 0)
  };
  [[nodiscard]] TwoBranch two_branch(const PointSet& ps,
                                     const std::function<std::pair<double, double>(const Point&)>& shapes) const;
  [[nodiscard]] static std::vector<Point> branch_points(const TwoBranch& tb, Branch b);
  [[nodiscard]] static std::string regime_note(const TwoBranch& tb, const char* first, const char* second);
  void fit_g0();
  void fit_mu_b();
  void fit_mu_s();
  void fit_J();
  void fit_J_slope(const TwoBranch& tb, const CoefficientFit& a, const CoefficientFit& b);

  // fits_cohesive.cpp
  using PointModel = std::function<bool(const Eigen::VectorXd&, const Point&, const cc::Parameters&, double&)>;
  struct NonlinearGroup {
    std::vector<const Coefficient*> specs;  // each with its closures::Parameters member
    Eigen::VectorXd scale;
  };
  [[nodiscard]] static std::vector<const Coefficient*> specs(std::initializer_list<const char*> names);
  void nonlinear_group(const NonlinearGroup& g, const PointSet& ps, const std::vector<Point>& pts,
                       const PointModel& point_model, const std::string& extra_note);
  void fit_coh_pressure();
  void fit_yield();
  void fit_e_coh();
};

}  // namespace cgcm::fit::detail
