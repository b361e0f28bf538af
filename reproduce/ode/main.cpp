// cgcm-ode-checks --out DIR [--quick]: the data tables (CSV) and plots (PNG, gnuplot) of
// issue 7: SUNDIALS integrations of the closed PTE and two-fluid ODEs. See README.md.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/os.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "closures/cohesive.hpp"
#include "reproduce/ode/compaction_dilation.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"
#include "reproduce/ode/homogeneous_shear.hpp"
#include "reproduce/ode/sundials.hpp"
#include "reproduce/ode/two_fluid_0d.hpp"
#include "solver/physics/terminal_velocity.hpp"

namespace fs = std::filesystem;
using namespace cgcm;
using closures::Parameters;
using ode::ShearModel;

namespace {

// A CSV with a '# title' line and a header line naming columns and units.
class Csv {
 public:
  Csv(const fs::path& path, const std::string& title, const std::string& header)
      : out_(fmt::output_file(path.string())) {
    out_.print("# {}\n{}\n", title, header);
    fmt::print("  wrote {}\n", path.string());
  }
  template <class... A>
  void row(fmt::format_string<A...> f, A&&... a) {
    out_.print(f, std::forward<A>(a)...);
    out_.print("\n");
  }
  void close() { out_.close(); }  // before gnuplot reads the file

 private:
  fmt::ostream out_;
};

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void gnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  const fs::path gp = dir / (name + ".gp");
  {
    auto f = fmt::output_file(gp.string());
    f.print("set datafile separator ','\nset terminal pngcairo size 900,650 noenhanced\nset output '{}'\n",
            (dir / (name + ".png")).string());
    f.print("{}\n", script);
  }
  const std::string cmd = "gnuplot '" + gp.string() + "'";
  if (std::system(cmd.c_str()) != 0) fmt::print("  gnuplot failed on {}\n", gp.string());
  else fmt::print("  wrote {}\n", (dir / (name + ".png")).string());
}

// Mean wall time of f() repeated until at least min_s have elapsed.
double timed(const std::function<void()>& f, double min_s = 0.02) {
  using C = std::chrono::steady_clock;
  const auto t0 = C::now();
  int n = 0;
  double el = 0.0;
  do {
    f();
    ++n;
    el = std::chrono::duration<double>(C::now() - t0).count();
  } while (el < min_s && n < 10000);
  return el / n;
}

const std::vector<double> kRtols = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};

// ------------------------------------------------------------------ analytic references
// Power-law coefficients taken from the closures at T = 1 (the closures are exact power
// laws in T on each branch): J_c = KJ T^1.5, J_g = cJ T^2, mu_s,g = cmu T, mu_s,c = Kmu T^.5.
struct Coeffs {
  double KJ, cJ, cmu, Kmu;
  Coeffs(const Parameters& p, double phi, double e)
      : KJ(closures::dissipation_J0(phi, 1.0, e, p)),
        cJ(closures::dissipation_gravitational(phi, 1.0, e, p)),
        cmu(closures::shear_viscosity_gravitational(phi, 1.0, p)),
        Kmu(closures::shear_viscosity_collisional(phi, 1.0, p)) {}
};

// Non-cohesive cooling: Haff until T* = (a/b)^2, then T ~ 1/t.
struct CoolingRef {
  double a, b, T0, Ts, ts;
  CoolingRef(const Parameters& p, double phi, double T0_) : T0(T0_) {
    const Coeffs c(p, phi, closures::effective_restitution(p));
    a = c.KJ / (1.5 * p.rho_s * phi);
    b = c.cJ / (1.5 * p.rho_s * phi);
    Ts = (a / b) * (a / b);
    ts = 2.0 / a * (1.0 / std::sqrt(Ts) - 1.0 / std::sqrt(T0));
  }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) return T0 / std::pow(1.0 + 0.5 * a * std::sqrt(T0) * t, 2);
    return Ts / (1.0 + b * Ts * (t - ts));
  }
};

// Cohesive cooling, eq334 at gammadot = 0 (see tests/ode/test_cooling.cpp for the derivation).
struct CohCoolingRef {
  double a1, b1, beta, c, T0, Ts, ts, Tcl, tcl;
  CohCoolingRef(const Parameters& p, double phi, double T0_) : T0(T0_) {
    const Coeffs k(p, phi, 0.0);
    a1 = k.KJ / (1.5 * p.rho_s * phi);
    b1 = k.cJ / (1.5 * p.rho_s * phi);
    const double e = closures::effective_restitution(p);
    beta = 1.0 - e * e;
    Tcl = ode::coh_clamp_temperature(p);
    c = Tcl * e * e;
    Ts = (a1 / b1) * (a1 / b1);
    const double q = std::sqrt(beta / c);
    ts = (std::atan(std::sqrt(T0) * q) - std::atan(std::sqrt(Ts) * q)) / (0.5 * a1 * std::sqrt(beta * c));
    tcl = ts + std::log(K(Ts) / K(Tcl)) / (b1 * c);
  }
  [[nodiscard]] double K(double T) const { return T / (beta * T + c); }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) {
      const double q = std::sqrt(beta / c);
      const double s = std::tan(std::atan(std::sqrt(T0) * q) - 0.5 * a1 * std::sqrt(beta * c) * t) / q;
      return s * s;
    }
    if (t <= tcl) {
      const double x = K(Ts) * std::exp(-b1 * c * (t - ts));
      return c * x / (1.0 - beta * x);
    }
    return Tcl / (1.0 + b1 * Tcl * (t - tcl));
  }
};

const char* branch(double a, double b) { return a <= b ? "g" : "c"; }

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
    gnuplot(dir, "cooling", fmt::format(R"(set logscale xy
set format y '%.0e'
set format x '1e%L'
set grid
set key bottom left
set xlabel 't [s]'
set ylabel 'T [m^2/s^2]'
set title 'Homogeneous cooling, phi = 0.3: Haff (t^-2) then gravitational (t^-1) branch'
set arrow from {0},1e-14 to {0},1 nohead dt 2
plot '{1}' every ::2 u 1:2 w l lw 3 t 'CVODE non-cohesive', '' every ::2 u 1:3 w l lw 1 dt 2 lc 'black' t 'analytic', \
     '' every ::2 u 1:5 w l lw 3 t 'CVODE cohesive A=1e-18 (eq 3.34)', '' every ::2 u 1:6 w l lw 1 dt 3 lc 'black' t 'analytic cohesive')",
                                        ref.ts, (dir / "cooling.csv").string()));
}

// ------------------------------------------------------------------ 2. shear rheology
void shear(const fs::path& dir, bool plots, bool quick) {
  fmt::print("== 2. homogeneous shear\n");
  const double phi = 0.3;
  struct Case {
    const char* name;
    ShearModel m;
    double A;
    closures::CohesivePteForm form;
  };
  const Case cases[] = {{"non_cohesive", ShearModel::non_cohesive, 0.0, closures::CohesivePteForm::table2},
                        {"cohesive_table2", ShearModel::cohesive, 1e-18, closures::CohesivePteForm::table2},
                        {"cohesive_eq334", ShearModel::cohesive, 1e-18, closures::CohesivePteForm::eq334}};
  Csv csv(dir / "shear_rheology.csv",
          fmt::format("Homogeneous simple shear, phi={}: steady states (all roots of the balance by scan + "
                      "KINSOL; CVODE steady state from T=1 for comparison); cohesive A=1e-18 J (Bo*=960)",
                      phi),
          "model,gamma_dot_1_s,root,stable,T_m2_s2,T_cvode_m2_s2,shear_stress_Pa,pressure_Pa,mu_branch,J_branch,"
          "tau_y_Pa,kinsol_iters,cvode_steps,cvode_rhs");
  const int n = quick ? 17 : 65;
  for (const auto& c : cases) {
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
  // Multiplicity scan: number of steady states over phi, A, form, gammadot.
  Csv mult(dir / "shear_multiplicity.csv",
           "Number of steady states of the shear balance (roots of ln(P/D) in T in [1e-26, 1e4] m^2/s^2, scanned at "
           "20 points/decade then KINSOL); >1 means multiple steady states and hysteresis",
           "model,form,hamaker_J,phi,gamma_dot_1_s,n_roots,T_roots_m2_s2");
  int max_roots = 0;
  const std::vector<double> phis = quick ? std::vector<double>{0.1, 0.3, 0.5, 0.6}
                                         : std::vector<double>{0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.58, 0.6, 0.605};
  for (const auto& c : cases) {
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
  // Hysteresis test by continuation: sweep gammadot up, then down, each CVODE run starting
  // from the previous steady state; with several stable roots the two sweeps would differ.
  Csv hyst(dir / "shear_hysteresis.csv",
           "Continuation sweeps of the shear steady state (CVODE from the previous steady T): up vs down in gammadot",
           "model,phi,gamma_dot_1_s,T_up_m2_s2,T_down_m2_s2,rel_difference");
  double worst = 0.0;
  for (const auto& c : cases) {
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
  csv.close();
  if (plots) {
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
}

// ------------------------------------------------------------------ 3. compaction / dilation
void compaction(const fs::path& dir, bool plots) {
  fmt::print("== 3. compaction / dilation\n");
  // |D| d / sqrt(T0) = 0.47: the bulk-viscous heating mu_b D^2 is comparable with the pressure
  // work, so the choice alpha_mub,com = 1.5 vs alpha_mub,dil = 1.0 shows in T(t).
  const double phi0 = 0.3, T0 = 1e-3, rate = 200.0;
  const auto t_out = ode::geometric_times(1e-6, 3e-3, 120);  // compaction: phi 0.3 -> 0.547
  struct Run {
    const char* name;
    double D;
    double alpha_com, alpha_dil;
  };
  const Run runs[] = {{"compaction, alpha_com = 1.5 (Table 2)", -rate, 1.5, 1.0},
                      {"compaction, alpha_com = 1.0 (symmetric)", -rate, 1.0, 1.0},
                      {"dilation, alpha_dil = 1.0 (Table 2)", rate, 1.5, 1.0},
                      {"dilation, alpha_dil = 1.5 (symmetric)", rate, 1.5, 1.5}};
  std::vector<ode::CompactionResult> res;
  for (const auto& r : runs) {
    Parameters p;
    p.alpha_mub_com = r.alpha_com;
    p.alpha_mub_dil = r.alpha_dil;
    res.push_back(ode::integrate_compaction(p, phi0, T0, r.D, t_out));
    fmt::print("  {}: flag {}, {} events, T_end = {:.6e}; {}\n", r.name, res.back().flag, res.back().events.size(),
               res.back().samples.back().T, res.back().stats.summary());
  }
  Csv csv(dir / "compaction_dilation.csv",
          fmt::format("Uniform compaction/dilation at |div u_s| = {} 1/s from phi={}, T={} m^2/s^2: (3/2) rho_s phi "
                      "dT/dt = -p D + mu_b D^2 - J_coll(D); Table 2 alpha_mub_com = 1.5, alpha_mub_dil = 1.0 vs "
                      "symmetric choices",
                      rate, phi0, T0),
          "t_s,phi_com,T_com_m2_s2,T_com_alpha1.0_m2_s2,phi_dil,T_dil_m2_s2,T_dil_alpha1.5_m2_s2");
  for (std::size_t i = 0; i < t_out.size(); ++i)
    csv.row("{:.6e},{:.8f},{:.8e},{:.8e},{:.8f},{:.8e},{:.8e}", res[0].samples[i].t, res[0].samples[i].phi,
            res[0].samples[i].T, res[1].samples[i].T, res[2].samples[i].phi, res[2].samples[i].T, res[3].samples[i].T);
  csv.close();
  if (plots)
    gnuplot(dir, "compaction_dilation", fmt::format(R"(set logscale xy
set format y '%.0e'
set format x '1e%L'
set grid
set key bottom left
set xlabel 't [s]'
set ylabel 'T [m^2/s^2]'
set title 'Uniform compaction (div u = -200/s) and dilation (+200/s), phi0 = 0.3: alpha_mub,com != alpha_mub,dil'
plot '{0}' u 1:3 w l lw 3 t 'compaction, alpha_com = 1.5 (Table 2)', '' u 1:4 w l lw 2 dt 2 t 'compaction, alpha_com = 1.0', \
     '' u 1:6 w l lw 3 t 'dilation, alpha_dil = 1.0 (Table 2)', '' u 1:7 w l lw 2 dt 2 t 'dilation, alpha_dil = 1.5')",
                                                    (dir / "compaction_dilation.csv").string()));
}

// ------------------------------------------------------------------ 4. two-fluid
void two_fluid(const fs::path& dir, bool plots) {
  fmt::print("== 4. 0-D two-fluid suspension\n");
  const Parameters p;
  Csv sum(dir / "two_fluid_steady.csv",
          "0-D two-fluid suspension: steady slip (KINSOL) and CVODE slip at t = 60 tau; tau = linear relaxation time; "
          "dilute limit vs solver terminal_velocity() and Table 1 (v_t = 0.219 m/s, tau_p^St = 0.026 s)",
          "drag,phi,steady_slip_m_s,cvode_slip_m_s,tau_relax_s,tau_p_St_s,v_t_solver_m_s,v_t_table1_m_s,cvode_steps,"
          "cvode_rhs,kinsol_iters");
  const double tau_st = p.rho_s * p.d * p.d / (18.0 * p.mu_g);
  physics::SettlingParticle sp{p.d, p.rho_s, p.g, p.rho_g, p.mu_g};
  std::vector<std::vector<ode::TwoFluidSample>> curves;
  const std::vector<double> phis = {1e-9, 0.01, 0.1, 0.3, 0.5};
  for (auto model : {physics::DragModel::wen_yu, physics::DragModel::beetstra}) {
    physics::DragLaw law;
    law.model = model;
    const double vt = physics::terminal_velocity(sp, law);
    for (double phi : phis) {
      const auto tp = ode::TwoFluidParams::from(p, phi, model);
      const auto ks = ode::two_fluid_steady_slip(tp);
      const double tau = ode::two_fluid_relaxation_time(tp, ks.u[0]);
      const auto r = ode::integrate_two_fluid(tp, ode::geometric_times(1e-4 * tau, 60.0 * tau, 100));
      if (model == physics::DragModel::wen_yu) curves.push_back(r.samples);
      sum.row("{},{:.1e},{:.9f},{:.9f},{:.6e},{:.6f},{:.9f},0.219,{},{},{}", physics::to_string(model), phi, ks.u[0],
              r.samples.back().slip, tau, tau_st, vt, r.stats.steps, r.stats.rhs_evals, ks.stats.newton_iters);
    }
  }
  Csv csv(dir / "two_fluid_relaxation.csv", "0-D two-fluid, Wen & Yu: slip w = u_g - v_p from rest, by phi",
          "phi,t_s,slip_m_s,v_p_m_s,u_g_m_s");
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (const auto& s : curves[k]) csv.row("{:.1e},{:.8e},{:.10e},{:.10e},{:.10e}", phis[k], s.t, s.slip, s.v, s.u);
  csv.close();
  if (plots) {
    std::string cmd;
    for (double phi : phis)
      cmd += fmt::format("{}'{}' u (abs($1 - {:.1e}) < {:.1e} ? $2 : 1/0):3 w l lw 2 t 'phi = {:.0e}'", cmd.empty() ? "" : ", ",
                         (dir / "two_fluid_relaxation.csv").string(), phi, 1e-3 * phi, phi);
    gnuplot(dir, "two_fluid_relaxation", "set logscale x\nset format x '1e%L'\nset grid\nset key top left\nset xlabel 't [s]'\n"
                                         "set ylabel 'slip u_g - v_p [m/s]'\nset title '0-D two-fluid (Wen & Yu): "
                                         "relaxation to the steady slip; phi -> 0: v_t = 0.2185 m/s'\nplot " + cmd);
  }
}

// ------------------------------------------------------------------ 6. tolerance vs cost
void tolerance_tables(const fs::path& dir) {
  fmt::print("== 6. accuracy vs cost\n");
  Csv csv(dir / "tolerance_cost.csv",
          "CVODE BDF: relative tolerance vs max relative error against the reference vs RHS evaluations and wall "
          "time (mean of repeats). atol = 1e-3 rtol on ln T / ln phi, 1e-6 rtol m/s for velocities",
          "system,reference,rtol,max_rel_error,steps,rhs_evals,rhs_evals_jac,err_test_fails,newton_iters,wall_s");
  // (a) cooling vs analytic
  {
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
  // (b) shear transient on the gravitational branch: logistic equation, analytic.
  {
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
  // (c) compaction/dilation, elastic case vs the linear sqrt(T) equation (RK4, 2e4 steps)
  {
    Parameters p;
    p.e_p = 1.0;
    p.mu_p = 0.0;
    const double phi0 = 0.3, T0 = 1e-4, D = -50.0, t_end = 0.01;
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
  // (d) two-fluid, phi = 0.3 Wen & Yu, slip history vs an rtol = 1e-13 run
  {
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
}

// ------------------------------------------------------------------ 6b. stiff: BDF vs ERK
void stiff(const fs::path& dir, bool quick) {
  fmt::print("== 6b. stiff near-jamming: BDF (CVODE) vs explicit RK (ARKODE ERKStep)\n");
  Csv csv(dir / "stiff_bdf_vs_erk.csv",
          "Stiff near-jamming cases, y = (ln phi, ln T) / ln T. compaction: phi 0.58 -> 0.6098 at div u = -0.05 1/s "
          "(t_end = 1.003 s); shear: phi = 0.6099 = phi_c - margin (g0 ~ 2e5), gammadot = 10 1/s, t_end = 10 s. "
          "error: relative error of T(t_end) vs CVODE rtol 1e-12",
          "case,method,rtol,flag,steps,step_attempts,rhs_evals,rhs_evals_jac,err_test_fails,newton_iters,wall_s,T_end_m2_s2,"
          "rel_error");
  Parameters p;
  struct Case {
    const char* name;
    int n;
    std::vector<double> y0;
    double t_end;
    ode::Rhs rhs;
  };
  const double D = -0.05;
  std::vector<Case> cases;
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
  for (auto& c : cases) {
    ode::Context ctx;
    ode::CvodeOptions ro;
    ro.rtol = 1e-12;
    ro.atol = {1e-15};
    ode::Cvode ref(ctx, c.rhs, 0.0, c.y0, ro);
    ref.advance(c.t_end);
    const double T_ref = std::exp(ref.y().back());
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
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
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cgcm-ode-checks: SUNDIALS checks of the closed PTE and two-fluid ODEs (issue 7)"};
  std::string out = "ode-checks";
  bool quick = false;
  app.add_option("--out", out, "output directory (CSV tables, PNG plots)");
  app.add_flag("--quick", quick, "coarser sweeps (for CI)");
  CLI11_PARSE(app, argc, argv);
  const fs::path dir(out);
  fs::create_directories(dir);
  const bool plots = have_gnuplot();
  if (!plots) fmt::print("gnuplot not found: writing CSV only\n");
  try {
    cooling(dir, plots);
    shear(dir, plots, quick);
    compaction(dir, plots);
    two_fluid(dir, plots);
    tolerance_tables(dir);
    stiff(dir, quick);
  } catch (const std::exception& e) {
    fmt::print(stderr, "cgcm-ode-checks: {}\n", e.what());
    return 1;
  }
  return 0;
}
