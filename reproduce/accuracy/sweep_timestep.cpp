// Sweep 1: dt = t_c / k.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reproduce/accuracy/capture.hpp"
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

// Cohesive head-on impacts (modified eq. 2.10, Y^S = 1e6 Pa) at the step a scene's automatic
// rule gives, dt = safety * t_c(1 m/s)/10 (automatic_step: the Hertz limit binds at 1e6 Pa;
// max_impact_speed 1 m/s is the scene default), against the same impacts at dt = t_c(v_c^EB)/50, the step of
// softening_capture.csv (where the modified model is within 1.1 % of the real particles):
// the capture speed and e_coh at 1.25, 2 and 8 times it.
void timestep_cohesive(const std::filesystem::path& out, bool quick) {
  CsvTable t(out / "timestep_cohesive.csv",
             {"Head-on cohesive impacts, modified eq. (2.10), Y^S = 1e6 Pa, e_p = 0.9, d = 75 um, at dt = safety * t_c(1 m/s)/10",
              "(the automatic rule of a scene, max_impact_speed 1 m/s); safety 0: the reference step t_c(v_c^EB)/50 of softening_capture.csv;",
              "v_capture by bisection to 1 %; e_coh at factor * the reference step's capture speed, mean over 16 contact-start phases (quick 4);",
              "ratios and differences against the reference step"},
             {"A [J]", "Bo* [-]", "safety [-]", "dt [s]", "k_at_v_c [-]", "v_capture [m/s]", "v_capture_ratio [-]",
              "e_coh_1.25 [-]", "e_coh_2 [-]", "e_coh_8 [-]", "e_coh_max_abs_diff [-]", "wall_per_impact [s]"});
  constexpr double y = 1e6;
  const int n_phase = quick ? 4 : 16;
  const double mg = particle_mass() * 9.81;
  for (double a : quick ? std::vector<double>{1e-18} : std::vector<double>{1e-19, 1e-18, 4e-18}) {
    CaptureSpec probe;
    probe.youngs = y;
    probe.cohesion = {dem::CohesionModel::modified, a};
    const double t_c0 = pair_contact_time(y, capture_dt_speed(probe));
    const double bond = physics::max_cohesive_force(a, diameter, s_min_real) / mg;
    const double dt_ref = t_c0 / 50.0;
    const double v_ref = cohesive_at_step(y, a, dt_ref, {}, n_phase).capture.speed;
    const std::vector<double> speeds = {1.25 * v_ref, 2.0 * v_ref, 8.0 * v_ref};
    std::vector<double> e_ref;
    for (double safety : {0.0, 0.25, 0.5, 1.0}) {  // 0: the reference step, first
      const double dt = safety > 0 ? automatic_step(y, safety) : dt_ref;
      const CohesiveAtStep c = cohesive_at_step(y, a, dt, speeds, n_phase);
      if (safety == 0) e_ref = c.e_coh;
      double diff = 0;
      for (std::size_t i = 0; i < speeds.size(); ++i) diff = std::max(diff, std::fabs(c.e_coh[i] - e_ref[i]));
      t.row({a, bond, safety, dt, c.k, c.capture.speed, c.capture.speed / v_ref, c.e_coh[0], c.e_coh[1], c.e_coh[2], diff,
             c.capture.wall_per_impact_s});
      std::printf("timestep cohesive A = %g safety %g: dt %.3e (k %.1f at v_c), v_capture ratio %.4f, max |e_coh diff| %.4f\n", a,
                  safety, dt, c.k, c.capture.speed / v_ref, diff);
    }
  }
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
  timestep_cohesive(out, quick);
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
