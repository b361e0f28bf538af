// Sweep 2: softening Y^S from 1e5 Pa towards Y^R = 7e10 Pa.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reproduce/accuracy/capture.hpp"
#include "reproduce/accuracy/clusters.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/csv.hpp"
#include "reproduce/accuracy/gas.hpp"
#include "reproduce/accuracy/sweeps.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "solver/physics/modified_cohesion.hpp"

namespace cgcm::accuracy {

using cgcm::dem::CohesionModel;

namespace {

void softening_gas(const std::filesystem::path& out, bool quick) {
  const double tau_st = physics::stokes_relaxation_time(diameter, density, 1.8e-5);
  const std::vector<double> measured = quick ? std::vector<double>{1e5, 1e6, 1e7} : std::vector<double>{1e5, 3e5, 1e6, 1e7, 1e8, 1e9, 1e10, 7e10};
  CsvTable t(out / "softening_gas.csv",
             {"Frictionless cooling gas, phi = 0.1, e_p = 0.9, v_rms0 = 0.2 m/s, dt = t_c(0.6 m/s)/25, to T/T0 = 0.25 (quick: 0.5), mean of 3 seeds (quick 1)",
              "measured = 0: wall time extrapolated from the stiffest measured Y with dt ~ t_c ~ Y^(-2/5) (same N)",
              "haff_ratio = fitted cooling rate / Haff (g0 eq. 3.6); Z = p/(rho_s phi T) vs kinetic theory 1 + 2(1+e)phi g0"},
             {"Y [Pa]", "measured [-]", "t_c [s]", "dt [s]", "haff_ratio [-]", "haff_ratio_sem [-]", "Z [-]", "Z_kinetic_theory [-]",
              "contacts_per_particle [-]", "wall_per_sim_s [s/s]", "wall_per_tau_st [s]"});
  GasSpec g;
  g.n_side = quick ? 8 : 10;
  g.k = 25;
  double last_y = 0, last_wall = 0;
  for (double y : measured) {
    g.youngs = y;
    const CoolingMean cm = haff_cooling_mean(g, quick ? 0.5 : 0.25, quick ? 1 : 3);
    const CoolingResult& c = cm.mean;
    const double w = c.wall_s / c.sim_time;
    t.row({y, 1, pair_contact_time(y, 3 * g.v_rms), c.dt, c.slope_ratio, cm.slope_ratio_sem, c.z_measured, c.z_kinetic,
           c.contact_fraction, w, w * tau_st});
    std::printf("softening gas Y = %g: Haff %.4f, Z %.4f (KT %.4f), contacts/particle %.4f, wall/s %.1f\n", y, c.slope_ratio,
                c.z_measured, c.z_kinetic, c.contact_fraction, w);
    last_y = y;
    last_wall = w;
  }
  for (double y : {1e10, 7e10}) {
    if (y <= last_y) continue;
    const double w = last_wall * std::pow(y / last_y, 0.4);
    t.row({y, 0, pair_contact_time(y, 3 * g.v_rms), pair_contact_time(y, 3 * g.v_rms) / g.k, NAN, NAN, NAN, NAN, NAN, w, w * tau_st});
  }
}

}  // namespace

// (c) a small cohesive gas at Bo* = 960 and 3840: coordination number and cluster sizes
void sweep_clusters(const std::filesystem::path& out, bool quick) {
  CsvTable t(out / "softening_clusters.csv",
             {"Cohesive cooling gas: 512 spheres, phi = 0.1, e_p = 0.9, mu_p = 0.5, rotation, v_rms0 = 0.02 m/s,",
              "10 initial mean free times, dt = t_c(max(3 v_rms0, 2 v_c^EB))/25; averages over the last 20 % of the run;",
              "model: 0 plain eq. (2.8) with Y, 1 modified eq. (2.10) with Y^S = Y (at Y^R both are the same model: one run)"},
             {"A [J]", "Bo* [-]", "Y [Pa]", "model [-]", "coordination [-]", "mean_cluster [-]", "weight_mean_cluster [-]",
              "largest_cluster [-]", "singlet_fraction [-]", "T_end_over_T0 [-]", "dt [s]", "wall [s]", "wall_per_sim_s [s/s]"});
  CsvTable h(out / "softening_cluster_sizes.csv",
             {"Cluster-size distribution at the end of the runs of softening_clusters.csv: fraction of particles in clusters of size s"},
             {"A [J]", "Y [Pa]", "model [-]", "s [-]", "particle_fraction [-]"});
  const double mg = particle_mass() * 9.81;
  struct Set {
    double hamaker;
    std::vector<double> ys;
  };
  const std::vector<Set> sets = quick ? std::vector<Set>{{1e-18, {1e6, 1e7}}}
                                      : std::vector<Set>{{1e-18, {1e6, 1e7, 1e8, 1e9, 7e10}}, {4e-18, {1e6, 1e7, 7e10}}};
  for (const Set& set : sets) {
    const double bond = physics::max_cohesive_force(set.hamaker, diameter, s_min_real) / mg;
    for (double y : set.ys)
      for (CohesionModel model : {CohesionModel::plain, CohesionModel::modified}) {
        if (y == young_real && model == CohesionModel::modified) continue;
        ClusterGasSpec s;
        s.youngs = y;
        s.model = model;
        s.hamaker = set.hamaker;
        const ClusterResult r = cohesive_gas(s);
        const double m = model == CohesionModel::plain ? 0 : 1;
        t.row({set.hamaker, bond, y, m, r.coordination, r.mean_cluster, r.weight_mean_cluster, r.largest_cluster,
               r.singlet_fraction, r.t_over_t0, r.dt, r.wall_s, r.wall_s / r.sim_time});
        const double n = std::pow(static_cast<double>(s.n_side), 3);
        for (std::size_t c = 1; c < r.size_histogram.size(); ++c)
          if (r.size_histogram[c] > 0) h.row({set.hamaker, y, m, static_cast<double>(c), r.size_histogram[c] / n});
        std::printf("clusters Bo* = %.0f Y = %g %s: coordination %.3f, mean cluster %.2f (weighted %.2f), largest %.0f, wall %.1f s\n",
                    bond, y, m ? "modified" : "plain", r.coordination, r.mean_cluster, r.weight_mean_cluster, r.largest_cluster,
                    r.wall_s);
        std::fflush(stdout);
      }
  }
}

namespace {

struct Case {
  double hamaker;
  double bond;
};

// The head-on impacts of the capture and restitution tables: e_p, dt = t_c / k, and the
// impact speeds of e_coh(v) as multiples of the reference capture speed.
constexpr double impact_e = 0.9, impact_k = 50;
constexpr std::array<double, 8> v_factors = {1.25, 1.5, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0};

// The Hamaker constants and their Bond numbers Bo* = F_coh,max / (m g).
std::vector<Case> softening_cases(bool quick) {
  const double mg = particle_mass() * 9.81;
  std::vector<Case> cases;
  for (double a : quick ? std::vector<double>{1e-19, 4e-18} : std::vector<double>{1e-19, 1e-18, 4e-18})
    cases.push_back({a, physics::max_cohesive_force(a, diameter, s_min_real) / mg});
  return cases;
}

// The reference of a case: the plain model with the real stiffness (both models coincide at
// Y^R), its capture speed and its e_coh at every v_factors speed.
struct Reference {
  CaptureSpec spec;
  CaptureResult capture;
  std::vector<double> e_ref;
};

Reference plain_reference(const Case& c) {
  Reference ref;
  ref.spec.youngs = young_real;
  ref.spec.restitution = impact_e;
  ref.spec.k = impact_k;
  ref.spec.cohesion = {CohesionModel::plain, c.hamaker};
  ref.capture = capture_speed(ref.spec);
  for (double f : v_factors) {
    ImpactSpec s;
    s.youngs = young_real;
    s.restitution = impact_e;
    s.speed = f * ref.capture.speed;
    s.k = impact_k;
    s.cohesion = ref.spec.cohesion;
    ref.e_ref.push_back(head_on_impact(s).restitution);
  }
  std::printf("softening capture A = %g (Bo* = %.0f): reference v_capture = %.4g m/s (%d impacts, %.1f s)\n", c.hamaker,
              c.bond, ref.capture.speed, ref.capture.impacts, ref.capture.wall_s);
  return ref;
}

// The softening_restitution.csv rows of (Y, model): e_coh at each v_factors speed (at Y^R the
// reference's own).
void restitution_rows(CsvTable& res, const Case& c, const Reference& ref, double y, CohesionModel model) {
  const double mcode = model == CohesionModel::plain ? 0 : 1;
  for (std::size_t i = 0; i < v_factors.size(); ++i) {
    double ec = ref.e_ref[i];
    if (y != young_real) {
      ImpactSpec s;
      s.youngs = y;
      s.restitution = impact_e;
      s.speed = v_factors[i] * ref.capture.speed;
      s.k = impact_k;
      s.cohesion = {model, c.hamaker};
      ec = head_on_impact(s).restitution;
    }
    res.row({c.hamaker, c.bond, y, mcode, v_factors[i], v_factors[i] * ref.capture.speed, ec, ref.e_ref[i]});
  }
}

// One (Y, model) of a case: the capture speed (a softened model whose eqs. 2.11-2.12 have no
// solution is one row with solvable = 0 and nothing more), then its restitution rows.
void soften(CsvTable& cap, CsvTable& res, const Case& c, const Reference& ref, double y, CohesionModel model) {
  const double mcode = model == CohesionModel::plain ? 0 : 1;
  double s_min_soft = s_min_real, s_o = 0;
  if (model == CohesionModel::modified) {
    try {
      const auto p = modified_params(y, c.hamaker);
      s_min_soft = p.s_min_soft;
      s_o = p.s_o;
    } catch (const physics::ModifiedCohesionError&) {
      cap.row({c.hamaker, c.bond, y, mcode, 0, NAN, NAN, NAN, NAN, energy_balance_capture_speed(c.hamaker, impact_e), NAN, NAN});
      std::printf("  Y = %g modified: eqs. (2.11)-(2.12) have no solution\n", y);
      return;
    }
  }
  const CaptureResult& vr = ref.capture;
  CaptureResult r = vr;
  if (y != young_real) {
    CaptureSpec s = ref.spec;
    s.youngs = y;
    s.cohesion.model = model;
    r = capture_speed(s);
  }
  const double dt = pair_contact_time(y, capture_dt_speed(ref.spec)) / impact_k;
  cap.row({c.hamaker, c.bond, y, mcode, 1, s_min_soft, s_o, r.speed, r.speed / vr.speed,
           energy_balance_capture_speed(c.hamaker, impact_e), dt, r.wall_per_impact_s});
  std::printf("  Y = %g %s: v_capture = %.4g m/s (ratio %.3f), %.3f s per impact\n", y,
              mcode ? "modified" : "plain", r.speed, r.speed / vr.speed, r.wall_per_impact_s);
  restitution_rows(res, c, ref, y, model);
}

}  // namespace

void sweep_softening(const std::filesystem::path& out, bool quick) {
  softening_gas(out, quick);
  const std::vector<Case> cases = softening_cases(quick);
  const std::vector<double> ys = quick ? std::vector<double>{1e5, 1e6, 1e7, 1e8, 7e10}
                                       : std::vector<double>{1e5, 3e5, 1e6, 1e7, 1e8, 1e9, 1e10, 7e10};
  CsvTable cap(out / "softening_capture.csv",
               {"Head-on cohesive impacts, d = 75 um, e_p = 0.9, dt = t_c(v_c^EB)/50; capture speed by bisection to 1 %",
                "model: 0 = plain eq. (2.8) with Y, 1 = modified eq. (2.10) with Y^S = Y (s_min^S, s_o from eqs. 2.11-2.12);",
                "ratio = v_capture / v_capture(plain, Y^R = 7e10) (the real-particle reference); v_c_EB = energy balance, real W_adh;",
                "solvable = 0: eqs. (2.11)-(2.12) have no solution for this Y^S (no run)"},
               {"A [J]", "Bo* [-]", "Y [Pa]", "model [-]", "solvable [-]", "s_min_soft [m]", "s_o [m]", "v_capture [m/s]",
                "ratio [-]", "v_c_EB [m/s]", "dt [s]", "wall_per_impact [s]"});
  CsvTable res(out / "softening_restitution.csv",
               {"Effective restitution e_coh = separation speed / impact speed at s_max, head-on, e_p = 0.9, dt = t_c(v)/50",
                "v = factor * v_capture(plain, Y^R); model: 0 plain eq. (2.8), 1 modified eq. (2.10); e_ref = plain at Y^R"},
               {"A [J]", "Bo* [-]", "Y [Pa]", "model [-]", "factor [-]", "v [m/s]", "e_coh [-]", "e_ref [-]"});
  for (const Case& c : cases) {
    const Reference ref = plain_reference(c);
    for (double y : ys)
      for (CohesionModel model : {CohesionModel::plain, CohesionModel::modified}) soften(cap, res, c, ref, y, model);
  }
}

}  // namespace cgcm::accuracy
