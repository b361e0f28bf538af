// cgcm-ode-checks sections 1 (homogeneous cooling) and 2 (homogeneous shear), README.md.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "closures/cohesive.hpp"
#include "reproduce/ode/check_output.hpp"
#include "reproduce/ode/check_references.hpp"
#include "reproduce/ode/checks.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"
#include "reproduce/ode/homogeneous_shear.hpp"

namespace cgcm::ode_checks {

using ode::ShearModel;

// ------------------------------------------------------------------ 1. cooling
void cooling(const fs::path& dir, bool plots) {
  fmt::print("== 1. homogeneous cooling\n");
  Parameters p;
  const double phi = 0.3, T0 = 1e-2;
  const CoolingRef ref(p, phi, T0);
  const auto t_out = ode::geometric_times(1e-6, 1e4, 250);
  const auto r = ode::integrate_cooling(p, phi, T0, t_out);
  Parameters pc;
  pc.hamaker = 1e-18;
  pc.cohesive_pte_form = closures::CohesivePteForm::eq334;
  const CohCoolingRef cref(pc, phi, T0);
  ode::CoolingOptions co;
  co.cohesive = true;
  const auto rc = ode::integrate_cooling(pc, phi, T0, t_out, co);
  Csv csv(dir / "cooling.csv",
          fmt::format("Homogeneous cooling phi={} T0={} m^2/s^2, CVODE BDF rtol 1e-10 on ln T, vs the analytic "
                      "branch solutions; cohesive: A=1e-18 J (Bo*=960), eq. 3.34 form at gammadot=0",
                      phi, T0),
          "t_s,T_m2_s2,T_analytic_m2_s2,rel_error,T_coh_m2_s2,T_coh_analytic_m2_s2,rel_error_coh");
  for (std::size_t i = 0; i < r.samples.size() && i < rc.samples.size(); ++i) {
    const double t = r.samples[i].t;
    csv.row("{:.8e},{:.10e},{:.10e},{:.3e},{:.10e},{:.10e},{:.3e}", t, r.samples[i].T, ref.T(t),
            r.samples[i].T / ref.T(t) - 1.0, rc.samples[i].T, cref.T(t), rc.samples[i].T / cref.T(t) - 1.0);
  }
  Csv ev(dir / "cooling_events.csv", "Kinks located by CVODE root finding (CVodeRootInit) and restarted across",
         "case,event,t_s,T_m2_s2,t_analytic_s,rel_error_t");
  for (const auto& e : r.events)
    ev.row("non_cohesive,min_switch_Jc_to_Jg,{:.12e},{:.8e},{:.12e},{:.2e}", e.t, std::exp(e.y[0]), ref.ts, e.t / ref.ts - 1);
  for (const auto& e : rc.events) {
    const bool clamp = e.info.size() > 1 && e.info[1] != 0;
    const double th = clamp ? cref.tcl : cref.ts;
    ev.row("cohesive_eq334,{},{:.12e},{:.8e},{:.12e},{:.2e}", clamp ? "e_coh_clamp" : "min_switch_Jc_to_Jg", e.t,
           std::exp(e.y[0]), th, e.t / th - 1);
  }
  fmt::print("  non-cohesive: {}\n  cohesive:     {}\n", r.stats.summary(), rc.stats.summary());
  csv.close();
  if (plots)
    gnuplot(dir, "cooling", kTemperatureHistoryAxes + fmt::format(R"(set title 'Homogeneous cooling, phi = 0.3: Haff (t^-2) then gravitational (t^-1) branch'
set arrow from {0},1e-14 to {0},1 nohead dt 2
plot '{1}' every ::2 u 1:2 w l lw 3 t 'CVODE non-cohesive', '' every ::2 u 1:3 w l lw 1 dt 2 lc 'black' t 'analytic', \
     '' every ::2 u 1:5 w l lw 3 t 'CVODE cohesive A=1e-18 (eq 3.34)', '' every ::2 u 1:6 w l lw 1 dt 3 lc 'black' t 'analytic cohesive')",
                                        ref.ts, (dir / "cooling.csv").string()));
}

// ------------------------------------------------------------------ 2. shear rheology
namespace {

struct ShearCase {
  const char* name;
  ShearModel m;
  double A;
  closures::CohesivePteForm form;
};
const ShearCase kShearCases[] = {{"non_cohesive", ShearModel::non_cohesive, 0.0, closures::CohesivePteForm::table2},
                                 {"cohesive_table2", ShearModel::cohesive, 1e-18, closures::CohesivePteForm::table2},
                                 {"cohesive_eq334", ShearModel::cohesive, 1e-18, closures::CohesivePteForm::eq334}};

// 2a. Steady states over gammadot at phi: every root of the balance (scan + KINSOL) beside the
// CVODE steady state from T = 1.
void shear_steady_states(const fs::path& dir, bool quick, double phi) {
  Csv csv(dir / "shear_rheology.csv",
          fmt::format("Homogeneous simple shear, phi={}: steady states (all roots of the balance by scan + "
                      "KINSOL; CVODE steady state from T=1 for comparison); cohesive A=1e-18 J (Bo*=960)",
                      phi),
          "model,gamma_dot_1_s,root,stable,T_m2_s2,T_cvode_m2_s2,shear_stress_Pa,pressure_Pa,mu_branch,J_branch,"
          "tau_y_Pa,kinsol_iters,cvode_steps,cvode_rhs");
  const int n = quick ? 17 : 65;
  for (const auto& c : kShearCases) {
    Parameters p;
    p.hamaker = c.A;
    p.cohesive_pte_form = c.form;
    const double ty = closures::yield_stress(phi, p);
    for (int i = 0; i < n; ++i) {
      const double gd = std::pow(10.0, -3.0 + 8.0 * i / (n - 1));
      const auto roots = ode::balance_roots(p, phi, gd, c.m, 1e-26, 1e4, 20);
      const auto cv = ode::steady_by_cvode(p, phi, gd, c.m, 1.0);
      int k = 0;
      for (const auto& rt : roots) {
        const double T = rt.T;
        const double e = c.m == ShearModel::cohesive ? closures::cohesive_restitution(T, p) : closures::effective_restitution(p);
        csv.row("{},{:.6e},{},{},{:.10e},{:.10e},{:.8e},{:.8e},{},{},{:.6e},{},{},{}", c.name, gd, k++, rt.stable ? 1 : 0, T,
                cv.T, ode::shear_stress(p, phi, T, gd, c.m), ode::particle_pressure(p, phi, T, c.m),
                branch(closures::shear_viscosity_gravitational(phi, T, p), closures::shear_viscosity_collisional(phi, T, p)),
                branch(closures::dissipation_gravitational(phi, T, e, p), closures::dissipation_collisional(phi, T, 0.0, e, p)),
                ty, rt.stats.newton_iters, cv.stats.steps, cv.stats.rhs_evals);
      }
    }
  }
}

// 2b. Multiplicity scan: number of steady states over phi, A, form, gammadot.
void shear_multiplicity(const fs::path& dir, bool quick) {
  Csv mult(dir / "shear_multiplicity.csv",
           "Number of steady states of the shear balance (roots of ln(P/D) in T in [1e-26, 1e4] m^2/s^2, scanned at "
           "20 points/decade then KINSOL); >1 means multiple steady states and hysteresis",
           "model,form,hamaker_J,phi,gamma_dot_1_s,n_roots,T_roots_m2_s2");
  int max_roots = 0;
  const std::vector<double> phis = quick ? std::vector<double>{0.1, 0.3, 0.5, 0.6}
                                         : std::vector<double>{0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.58, 0.6, 0.605};
  for (const auto& c : kShearCases) {
    for (double A : c.m == ShearModel::cohesive ? std::vector<double>{1e-19, 1e-18, 4e-18} : std::vector<double>{0.0}) {
      Parameters p;
      p.hamaker = A;
      p.cohesive_pte_form = c.form;
      for (double ph : phis) {
        for (double lg = -3.0; lg <= 5.0 + 1e-9; lg += quick ? 1.0 : 0.25) {
          const double gd = std::pow(10.0, lg);
          const auto roots = ode::balance_roots(p, ph, gd, c.m, 1e-26, 1e4, 20);
          std::string Ts;
          for (const auto& r : roots) Ts += fmt::format("{}{:.4e}", Ts.empty() ? "" : ";", r.T);
          mult.row("{},{},{:.1e},{},{:.4e},{},{}", c.m == ShearModel::cohesive ? "cohesive" : "non_cohesive",
                   c.m == ShearModel::cohesive ? (c.form == closures::CohesivePteForm::table2 ? "table2" : "eq334") : "-", A,
                   ph, gd, roots.size(), Ts);
          max_roots = std::max(max_roots, static_cast<int>(roots.size()));
        }
      }
    }
  }
  fmt::print("  largest number of steady states found in the scan: {}\n", max_roots);
}

// 2c. Hysteresis test by continuation: sweep gammadot up, then down, each CVODE run starting
// from the previous steady state; with several stable roots the two sweeps would differ.
void shear_hysteresis(const fs::path& dir, bool quick) {
  Csv hyst(dir / "shear_hysteresis.csv",
           "Continuation sweeps of the shear steady state (CVODE from the previous steady T): up vs down in gammadot",
           "model,phi,gamma_dot_1_s,T_up_m2_s2,T_down_m2_s2,rel_difference");
  double worst = 0.0;
  for (const auto& c : kShearCases) {
    for (double ph : {0.1, 0.3, 0.55}) {
      Parameters p;
      p.hamaker = c.A;
      p.cohesive_pte_form = c.form;
      const int m = quick ? 17 : 49;
      std::vector<double> gds(static_cast<std::size_t>(m)), up(gds.size()), down(gds.size());
      for (int i = 0; i < m; ++i) gds[static_cast<std::size_t>(i)] = std::pow(10.0, -3.0 + 8.0 * i / (m - 1));
      double T = 1e-20;
      for (std::size_t i = 0; i < gds.size(); ++i) up[i] = T = ode::steady_by_cvode(p, ph, gds[i], c.m, T).T;
      for (std::size_t i = gds.size(); i-- > 0;) down[i] = T = ode::steady_by_cvode(p, ph, gds[i], c.m, T).T;
      for (std::size_t i = 0; i < gds.size(); ++i) {
        const double rd = std::abs(up[i] / down[i] - 1.0);
        worst = std::max(worst, rd);
        hyst.row("{},{},{:.6e},{:.10e},{:.10e},{:.2e}", c.name, ph, gds[i], up[i], down[i], rd);
      }
    }
  }
  fmt::print("  continuation up vs down: largest relative difference of the steady T {:.2e}\n", worst);
}

void shear_plot(const fs::path& dir) {
  const std::string f = (dir / "shear_rheology.csv").string();
  gnuplot(dir, "shear_rheology", fmt::format(R"(set multiplot layout 1,2
set logscale xy
set format y '%.0e'
set format x '1e%L'
set grid
set key top left
set xlabel 'shear rate [1/s]'
set ylabel 'shear stress [Pa]'
set title 'phi = 0.3: shear stress (steady states)'
plot '{0}' u ((strcol(1) eq 'non_cohesive') ? $2 : 1/0):7 w lp pt 7 ps 0.5 t 'non-cohesive', \
     '' u ((strcol(1) eq 'cohesive_table2') ? $2 : 1/0):7 w lp pt 7 ps 0.5 t 'cohesive, Table 2 form', \
     '' u ((strcol(1) eq 'cohesive_eq334') ? $2 : 1/0):7 w lp pt 6 ps 0.5 t 'cohesive, eq. 3.34 form', \
     '' u ((strcol(1) eq 'cohesive_table2') ? $2 : 1/0):11 w l dt 2 lc 'black' t 'yield stress tau_y'
set ylabel 'particle pressure [Pa]'
set title 'phi = 0.3: pressure (cohesive p < 0 at low T)'
unset logscale y
set logscale y
plot '{0}' u ((strcol(1) eq 'non_cohesive') ? $2 : 1/0):8 w lp pt 7 ps 0.5 t 'non-cohesive', \
     '' u ((strcol(1) eq 'cohesive_table2') ? $2 : 1/0):($8 > 0 ? $8 : 1/0) w lp pt 7 ps 0.5 t 'cohesive Table 2 (p > 0 only)', \
     '' u ((strcol(1) eq 'cohesive_eq334') ? $2 : 1/0):($8 > 0 ? $8 : 1/0) w lp pt 6 ps 0.5 t 'cohesive eq. 3.34 (p > 0 only)'
unset multiplot)",
                                               f));
}

}  // namespace

void shear(const fs::path& dir, bool plots, bool quick) {
  fmt::print("== 2. homogeneous shear\n");
  const double phi = 0.3;
  shear_steady_states(dir, quick, phi);
  shear_multiplicity(dir, quick);
  shear_hysteresis(dir, quick);
  if (plots) shear_plot(dir);
}

}  // namespace cgcm::ode_checks
