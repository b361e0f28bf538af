// cgcm-ode-checks sections 6 (accuracy vs cost of CVODE on the four systems) and 6b (stiff
// near-jamming cases, BDF vs explicit RK), README.md.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "closures/cohesive.hpp"
#include "reproduce/ode/check_output.hpp"
#include "reproduce/ode/check_references.hpp"
#include "reproduce/ode/checks.hpp"
#include "reproduce/ode/compaction_dilation.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"
#include "reproduce/ode/homogeneous_shear.hpp"
#include "reproduce/ode/integrate.hpp"
#include "reproduce/ode/sundials.hpp"
#include "reproduce/ode/two_fluid_0d.hpp"

namespace cgcm::ode_checks {

using ode::ShearModel;

namespace {

// 6(a) cooling vs analytic
void tolerance_cooling(Csv& csv) {
  Parameters p;
  const CoolingRef ref(p, 0.3, 1e-2);
  const auto t_out = ode::geometric_times(1e-6, 1e4, 100);
  for (double rtol : kRtols) {
    ode::CoolingOptions o;
    o.rtol = rtol;
    o.atol = 1e-3 * rtol;
    ode::CoolingResult r;
    const double w = timed([&] { r = ode::integrate_cooling(p, 0.3, 1e-2, t_out, o); });
    double err = 0.0;
    for (const auto& s : r.samples) err = std::max(err, std::abs(s.T / ref.T(s.t) - 1.0));
    csv.row("cooling,analytic Haff+gravitational,{:.0e},{:.3e},{},{},{},{},{},{:.3e}", rtol, err, r.stats.steps,
            r.stats.rhs_evals, r.stats.rhs_evals_jac, r.stats.err_test_fails, r.stats.newton_iters, w);
  }
}

// 6(b) shear transient on the gravitational branch: logistic equation, analytic.
void tolerance_shear(Csv& csv) {
  Parameters p;
  const double phi = 0.3, gd = 1.0;
  const Coeffs c(p, phi, closures::effective_restitution(p));
  const double k = c.cmu * gd * gd / (1.5 * p.rho_s * phi), Tss = c.cmu * gd * gd / c.cJ, T0 = 10.0 * Tss;
  auto Tref = [&](double t) { return Tss / (1.0 + (Tss / T0 - 1.0) * std::exp(-k * t)); };
  const auto t_out = ode::geometric_times(1e-3 / k, 30.0 / k, 100);
  for (double rtol : kRtols) {
    ode::SteadyState dummy;
    ode::SolverStats st;
    double err = 0.0;
    const double w = timed([&] {
      ode::Context ctx;
      ode::CvodeOptions o;
      o.rtol = rtol;
      o.atol = {1e-3 * rtol};
      ode::Cvode cv(ctx, [&](double, const double* y, double* yd) {
        const double T = std::exp(y[0]);
        yd[0] = ode::shear_dTdt(p, phi, T, gd, ShearModel::non_cohesive) / T;
      }, 0.0, {std::log(T0)}, o);
      err = 0.0;
      for (double t : t_out) {
        cv.advance(t);
        err = std::max(err, std::abs(std::exp(cv.y()[0]) / Tref(t) - 1.0));
      }
      st = cv.stats();
    });
    csv.row("shear,analytic logistic (gravitational branch gd=1/s),{:.0e},{:.3e},{},{},{},{},{},{:.3e}", rtol, err,
            st.steps, st.rhs_evals, st.rhs_evals_jac, st.err_test_fails, st.newton_iters, w);
  }
}

// The elastic (e_p = 1) compaction reference: sqrt(T) obeys a linear ODE,
// d sqrt(T)/dt = -(H/phi)/3 D sqrt(T) + C_b D^2 / (3 rho_s phi), integrated by RK4 in 4e4 steps,
// sampled every 400.
struct ElasticReference {
  std::vector<double> t, sqrt_T;
};
ElasticReference elastic_compaction_reference(const Parameters& p, double phi0, double T0, double D, double t_end) {
  auto f = [&](double t, double s) {
    const double phi = phi0 * std::exp(-D * t);
    const double Hp = closures::pressure_factor(phi, p) / phi;
    const double Cb = closures::bulk_viscosity(phi, 1.0, D, p);
    return -Hp / 3.0 * D * s + Cb * D * D / (3.0 * p.rho_s * phi);
  };
  const int n = 40000;
  double s = std::sqrt(T0), t = 0.0;
  std::vector<double> ts, sref;
  const double dt = t_end / n;
  for (int i = 0; i < n; ++i, t += dt) {
    const double k1 = f(t, s), k2 = f(t + dt / 2, s + dt / 2 * k1), k3 = f(t + dt / 2, s + dt / 2 * k2),
                 k4 = f(t + dt, s + dt * k3);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if ((i + 1) % 400 == 0) {
      ts.push_back(t + dt);
      sref.push_back(s);
    }
  }
  return {ts, sref};
}

// 6(c) compaction/dilation, elastic case vs the linear sqrt(T) equation (RK4, 2e4 steps)
void tolerance_compaction(Csv& csv) {
  Parameters p;
  p.e_p = 1.0;
  p.mu_p = 0.0;
  const double phi0 = 0.3, T0 = 1e-4, D = -50.0, t_end = 0.01;
  const ElasticReference ref = elastic_compaction_reference(p, phi0, T0, D, t_end);
  const std::vector<double>& ts = ref.t;
  const std::vector<double>& sref = ref.sqrt_T;
  for (double rtol : kRtols) {
    ode::CompactionOptions o;
    o.rtol = rtol;
    o.atol = 1e-3 * rtol;
    ode::CompactionResult r;
    const double w = timed([&] { r = ode::integrate_compaction(p, phi0, T0, D, ts, o); });
    double err = 0.0;
    for (std::size_t i = 0; i < r.samples.size(); ++i)
      err = std::max(err, std::abs(r.samples[i].T / (sref[i] * sref[i]) - 1.0));
    csv.row("compaction,elastic exact (RK4 of linear sqrt(T) eq.),{:.0e},{:.3e},{},{},{},{},{},{:.3e}", rtol, err,
            r.stats.steps, r.stats.rhs_evals, r.stats.rhs_evals_jac, r.stats.err_test_fails, r.stats.newton_iters, w);
  }
}

// 6(d) two-fluid, phi = 0.3 Wen & Yu, slip history vs an rtol = 1e-13 run
void tolerance_two_fluid(Csv& csv) {
  const Parameters p;
  const auto tp = ode::TwoFluidParams::from(p, 0.3);
  const double tau = ode::two_fluid_relaxation_time(tp, ode::two_fluid_steady_slip(tp).u[0]);
  const auto t_out = ode::geometric_times(1e-3 * tau, 30.0 * tau, 60);
  const auto ref = ode::integrate_two_fluid(tp, t_out, 1e-13, 1e-18);
  for (double rtol : kRtols) {
    ode::TwoFluidResult r;
    const double w = timed([&] { r = ode::integrate_two_fluid(tp, t_out, rtol, 1e-6 * rtol); });
    double err = 0.0;
    for (std::size_t i = 0; i < r.samples.size(); ++i)
      err = std::max(err, std::abs(r.samples[i].slip / ref.samples[i].slip - 1.0));
    csv.row("two_fluid,CVODE rtol 1e-13 run (phi=0.3 Wen-Yu),{:.0e},{:.3e},{},{},{},{},{},{:.3e}", rtol, err,
            r.stats.steps, r.stats.rhs_evals, r.stats.rhs_evals_jac, r.stats.err_test_fails, r.stats.newton_iters, w);
  }
}

}  // namespace

// ------------------------------------------------------------------ 6. tolerance vs cost
void tolerance_tables(const fs::path& dir) {
  fmt::print("== 6. accuracy vs cost\n");
  Csv csv(dir / "tolerance_cost.csv",
          "CVODE BDF: relative tolerance vs max relative error against the reference vs RHS evaluations and wall "
          "time (mean of repeats). atol = 1e-3 rtol on ln T / ln phi, 1e-6 rtol m/s for velocities",
          "system,reference,rtol,max_rel_error,steps,rhs_evals,rhs_evals_jac,err_test_fails,newton_iters,wall_s");
  tolerance_cooling(csv);
  tolerance_shear(csv);
  tolerance_compaction(csv);
  tolerance_two_fluid(csv);
}

// ------------------------------------------------------------------ 6b. stiff: BDF vs ERK
namespace {

struct StiffCase {
  const char* name;
  int n;
  std::vector<double> y0;
  double t_end;
  ode::Rhs rhs;
};

// The near-jamming cases, y = (ln phi, ln T) / ln T; their right-hand sides refer to p.
std::vector<StiffCase> stiff_cases(const Parameters& p) {
  const double D = -0.05;
  std::vector<StiffCase> cases;
  cases.push_back({"compaction_0.58_to_0.6098", 2, {std::log(0.58), std::log(1e-2)}, std::log(0.6098 / 0.58) / -D,
                   [&p, D](double, const double* y, double* yd) {
                     const double phi = std::exp(y[0]), T = std::exp(y[1]);
                     yd[0] = -D;
                     yd[1] = ode::compaction_dTdt(p, phi, T, D) / T;
                   }});
  cases.push_back({"shear_phi_0.6099", 1, {std::log(1e-2)}, 10.0, [&p](double, const double* y, double* yd) {
                     const double T = std::exp(y[0]);
                     yd[0] = ode::shear_dTdt(p, 0.6099, T, 10.0, ShearModel::non_cohesive) / T;
                   }});
  return cases;
}

// One case at one rtol: CVODE BDF, then ARKODE ERK of orders 2 (not with quick) and 4, each
// against T_ref (CVODE at rtol 1e-12).
void stiff_rows(Csv& csv, const ode::Context& ctx, const StiffCase& c, double rtol, double T_ref, bool quick) {
  {
    ode::CvodeOptions o;
    o.rtol = rtol;
    o.atol = {1e-3 * rtol};
    ode::Cvode cv(ctx, c.rhs, 0.0, c.y0, o);
    const int flag = cv.advance(c.t_end);
    const auto s = cv.stats();
    const double T = std::exp(cv.y().back());
    csv.row("{},CVODE_BDF,{:.0e},{},{},{},{},{},{},{},{:.3e},{:.8e},{:.3e}", c.name, rtol, flag, s.steps, s.step_attempts,
            s.rhs_evals, s.rhs_evals_jac, s.err_test_fails, s.newton_iters, s.wall_s, T, T / T_ref - 1.0);
    fmt::print("  {} BDF rtol {:.0e}: {}\n", c.name, rtol, s.summary());
  }
  for (int order : {2, 4}) {
    if (quick && order == 2) continue;
    ode::ErkOptions eo;
    eo.rtol = rtol;
    eo.atol = 1e-3 * rtol;
    eo.order = order;
    eo.max_steps = quick ? 2000000 : 20000000;
    ode::Erk erk(ctx, c.rhs, 0.0, c.y0, eo);
    const int flag = erk.advance(c.t_end);
    const auto s = erk.stats();
    const double T = std::exp(erk.y().back());
    csv.row("{},ARKODE_ERK_order{},{:.0e},{},{},{},{},{},{},{},{:.3e},{:.8e},{:.3e}", c.name, order, rtol, flag, s.steps,
            s.step_attempts, s.rhs_evals, s.rhs_evals_jac, s.err_test_fails, s.newton_iters, s.wall_s, T,
            T / T_ref - 1.0);
    fmt::print("  {} ERK{} rtol {:.0e}: flag {} {}\n", c.name, order, rtol, flag, s.summary());
  }
}

}  // namespace

void stiff(const fs::path& dir, bool quick) {
  fmt::print("== 6b. stiff near-jamming: BDF (CVODE) vs explicit RK (ARKODE ERKStep)\n");
  Csv csv(dir / "stiff_bdf_vs_erk.csv",
          "Stiff near-jamming cases, y = (ln phi, ln T) / ln T. compaction: phi 0.58 -> 0.6098 at div u = -0.05 1/s "
          "(t_end = 1.003 s); shear: phi = 0.6099 = phi_c - margin (g0 ~ 2e5), gammadot = 10 1/s, t_end = 10 s. "
          "error: relative error of T(t_end) vs CVODE rtol 1e-12",
          "case,method,rtol,flag,steps,step_attempts,rhs_evals,rhs_evals_jac,err_test_fails,newton_iters,wall_s,T_end_m2_s2,"
          "rel_error");
  Parameters p;
  for (const auto& c : stiff_cases(p)) {
    ode::Context ctx;
    ode::CvodeOptions ro;
    ro.rtol = 1e-12;
    ro.atol = {1e-15};
    ode::Cvode ref(ctx, c.rhs, 0.0, c.y0, ro);
    ref.advance(c.t_end);
    const double T_ref = std::exp(ref.y().back());
    for (double rtol : {1e-4, 1e-6, 1e-8}) stiff_rows(csv, ctx, c, rtol, T_ref, quick);
  }
}
}  // namespace cgcm::ode_checks
