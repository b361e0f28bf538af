// cgcm-ode-checks sections 3 (uniform compaction / dilation) and 4 (0-D two-fluid), README.md.
#include <fmt/core.h>

#include <string>
#include <vector>

#include "closures/parameters.hpp"
#include "reproduce/ode/check_output.hpp"
#include "reproduce/ode/checks.hpp"
#include "reproduce/ode/compaction_dilation.hpp"
#include "reproduce/ode/integrate.hpp"
#include "reproduce/ode/two_fluid_0d.hpp"
#include "solver/physics/terminal_velocity.hpp"

namespace cgcm::ode_checks {

using closures::Parameters;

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
    gnuplot(dir, "compaction_dilation", kTemperatureHistoryAxes + fmt::format(R"(set title 'Uniform compaction (div u = -200/s) and dilation (+200/s), phi0 = 0.3: alpha_mub,com != alpha_mub,dil'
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

}  // namespace cgcm::ode_checks
