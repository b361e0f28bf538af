// Sweep 1: dt = t_c / k.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/csv.hpp"
#include "reproduce/accuracy/gas.hpp"
#include "reproduce/accuracy/sweeps.hpp"
#include "solver/physics/characteristic_scales.hpp"

namespace cgcm::accuracy {

namespace {

struct PhaseStats {
  double mean_abs = 0, max_abs = 0, wall = 0;
};

// Restitution error |e/e_p - 1| over n_phase contact-start phases (gap offsets j/n v dt).
PhaseStats restitution_error(ImpactSpec s, int n_phase) {
  PhaseStats st;
  for (int j = 0; j < n_phase; ++j) {
    s.phase = static_cast<double>(j) / n_phase;
    const ImpactResult r = head_on_impact(s);
    const double err = std::fabs(r.restitution / s.restitution - 1);
    st.mean_abs += err / n_phase;
    st.max_abs = std::max(st.max_abs, err);
    st.wall += r.wall_s / n_phase;
  }
  return st;
}

}  // namespace

void sweep_timestep(const std::filesystem::path& out, bool quick) {
  const std::vector<double> ks = quick ? std::vector<double>{5, 10, 20, 50, 100}
                                       : std::vector<double>{5, 7, 10, 15, 20, 30, 50, 70, 100};
  const double y = 1e6;  // Table 1's Y^S
  const int n_phase = quick ? 4 : 16;
  const double tau_st = physics::stokes_relaxation_time(diameter, density, 1.8e-5);
  {
    CsvTable t(out / "timestep_collision.csv",
               {"Head-on binary collisions, d = 75 um, Y = 1e6 Pa, nu = 0.42, dt = t_c(v)/k (Hertz contact time at v)",
                "refused = 1: the engine's default rule (dt <= min(t_c/10, 0.2 t_R), max_impact_speed = v) throws for this dt;",
                "the runs are then made with allow_dt_above_limit = true. Restitution errors |e/e_p - 1| over contact-start phases (mean, max);",
                "contact_err: e_p = 1, phase 0, against t_c = 2.8683 (m*^2/(r* Y*^2 v))^(1/5)"},
               {"k [-]", "v [m/s]", "dt [s]", "refused [-]", "e0.9_mean_abs_err [-]", "e0.9_max_abs_err [-]",
                "e0.5_mean_abs_err [-]", "e0.5_max_abs_err [-]", "contact_err [-]", "wall_per_impact [s]"});
    std::ofstream msg(out / "timestep_refusal.txt");
    for (double v : {0.02, 0.2, 2.0})
      for (double k : ks) {
        ImpactSpec s;
        s.youngs = y;
        s.speed = v;
        s.k = k;
        s.allow_dt_above_limit = false;
        double refused = 0;
        try {
          (void)head_on_impact(s);
        } catch (const std::invalid_argument& e) {
          refused = 1;
          msg << "k = " << k << ", v = " << v << " m/s: " << e.what() << "\n";
        }
        s.allow_dt_above_limit = true;
        s.restitution = 0.9;
        const PhaseStats e9 = restitution_error(s, n_phase);
        s.restitution = 0.5;
        const PhaseStats e5 = restitution_error(s, n_phase);
        s.restitution = 1.0;
        const ImpactResult r1 = head_on_impact(s);
        t.row({k, v, r1.dt, refused, e9.mean_abs, e9.max_abs, e5.mean_abs, e5.max_abs, r1.contact_time / r1.t_c - 1,
               (e9.wall + e5.wall) / 2});
        std::printf("timestep collision k = %g v = %g: |e0.9 err| %.2e (max %.2e), |e0.5 err| %.2e (max %.2e), t_c err %.2e%s\n",
                    k, v, e9.mean_abs, e9.max_abs, e5.mean_abs, e5.max_abs, r1.contact_time / r1.t_c - 1,
                    refused ? " (refused by the default rule)" : "");
      }
  }
  CsvTable t(out / "timestep_gas.csv",
             {"Frictionless granular gas, phi = 0.1, Y = 1e6 Pa, v_rms0 = 0.2 m/s, dt = t_c(3 v_rms0)/k",
              "elastic: e_p = 1, max |E - E0|/E0 (kinetic + Hertz elastic) over the run; cooling: e_p = 0.9 to T/T0 = 0.25 (quick 0.5)",
              "haff_ratio = fitted d(1/sqrt T)/dt / (K/2), g0 eq. (3.6), mean over seeds (sem: its standard error);",
              "Z = p/(rho_s phi T); wall per simulated second and per tau_p^St = 0.026 s (N particles)"},
             {"k [-]", "dt [s]", "N [-]", "elastic_max_drift [-]", "elastic_collisions_per_particle [-]", "haff_ratio [-]",
              "haff_ratio_sem [-]", "Z [-]", "Z_kinetic_theory [-]", "wall_per_sim_s [s/s]", "wall_per_tau_st [s]"});
  GasSpec g;
  g.n_side = quick ? 8 : 10;
  const double free_times = quick ? 5 : 20;
  const double t_end = quick ? 0.5 : 0.25;
  const int seeds = quick ? 1 : 4;
  for (double k : ks) {
    g.k = k;
    const ElasticResult el = elastic_drift(g, free_times);
    const CoolingMean co = haff_cooling_mean(g, t_end, seeds);
    const double wall_per_s = co.mean.wall_s / co.mean.sim_time;
    t.row({k, co.mean.dt, std::pow(static_cast<double>(g.n_side), 3), el.max_drift, el.collisions_per_particle,
           co.mean.slope_ratio, co.slope_ratio_sem, co.mean.z_measured, co.mean.z_kinetic, wall_per_s, wall_per_s * tau_st});
    std::printf("timestep gas k = %g: drift %.2e, Haff %.4f +- %.4f, Z %.4f (KT %.4f), wall/s %.1f\n", k, el.max_drift,
                co.mean.slope_ratio, co.slope_ratio_sem, co.mean.z_measured, co.mean.z_kinetic, wall_per_s);
  }
}

}  // namespace cgcm::accuracy
