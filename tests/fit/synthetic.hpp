#pragma once
// Synthetic cgcm-analyze tables generated from the closures with KNOWN coefficients (chosen
// away from the published ones) plus Gaussian noise of the stated se, written as real CSV
// files (cgcm_analysis' CsvTable, the columns of analyze.cpp write_tables) and an index.json
// in the layout of reproduce/profiles/README.md.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "closures/cohesive.hpp"
#include "closures/non_cohesive.hpp"
#include "figures/analysis/csv_table.hpp"

namespace cgcm::fit::testing {

namespace cc = cgcm::closures;
namespace fs = std::filesystem;
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Noise seed of the CLI test (any seed: it checks files and output, not coverage).
inline constexpr unsigned kSeed = 1;

// The truth: Table 2 coefficients deliberately different from the published ones.
struct Truth {
  cc::Parameters c;
  double alpha_J0 = 0.92;  // prefactor of J_0, eq. (3.15) (published: 1)
  Truth() {
    c.phi_c = 0.635;
    c.alpha_g0 = 0.75;
    c.alpha_mub_com = 2.0;
    c.alpha_mub_dil = 0.75;
    c.alpha_mus_g = 5.5;
    c.alpha_0 = 2.4;
    c.alpha_Jg = 30.0;
    c.alpha_Ju = 2.6;
    c.alpha_coh1 = 4.5e-3;
    c.alpha_coh2 = 2.4e-3;
    c.phi_a = 0.26;
    c.f_phi_c3 = 0.031;
    c.f_phi_c2 = -0.024;
    c.f_phi_c1 = 0.0058;
    c.f_phi_c0 = 0.0007;
    c.alpha_w = 10.0;
    c.alpha_e = 1.5e-5;  // published 1e-7: at that size e_coh hardly shows in J (see the weak-constraint test)
    c.alpha_coh3 = 0.8;
  }
  [[nodiscard]] double value(const std::string& name) const {
    if (name == "alpha_J0") return alpha_J0;
    const std::pair<const char*, double> v[] = {
        {"phi_c", c.phi_c},           {"alpha_g0", c.alpha_g0},       {"alpha_mub_com", c.alpha_mub_com},
        {"alpha_mub_dil", c.alpha_mub_dil}, {"alpha_mus_g", c.alpha_mus_g}, {"alpha_0", c.alpha_0},
        {"alpha_Jg", c.alpha_Jg},     {"alpha_Ju", c.alpha_Ju},       {"alpha_coh1", c.alpha_coh1},
        {"alpha_coh2", c.alpha_coh2}, {"phi_a", c.phi_a},             {"f_phi_c3", c.f_phi_c3},
        {"f_phi_c2", c.f_phi_c2},     {"f_phi_c1", c.f_phi_c1},       {"f_phi_c0", c.f_phi_c0},
        {"alpha_w", c.alpha_w},       {"alpha_e", c.alpha_e},         {"alpha_coh3", c.alpha_coh3}};
    for (const auto& [n, x] : v) {
      if (name == n) return x;
    }
    throw std::out_of_range(name);
  }
};

struct SyntheticRun {
  std::string name;
  double d = 75e-6, g = 9.81, rho_p = 1500.0, e_p = 0.9, mu_p = 0.5;
  double F_coh_max = 0.0;  // > 0: cohesive
  double T_lo = 1e-6, T_hi = 1e-2;
  int n_T = 20;
  std::vector<double> phis = [] {
    std::vector<double> v;
    for (int k = 0; k < 18; ++k) v.push_back(0.045 + 0.03 * k);  // bin centres 0.045 ... 0.555
    return v;
  }();
};

struct Perturbation {
  double mu_b_T_exponent = 0.5;  // generate mu_b ~ T^this (the model has 1/2)
  double shear_phi_c = nan;      // generate mu_s with this phi_c in g0 (the model uses the fitted phi_c)
  std::size_t bulk_rows = 0;     // > 0: keep only this many rows of bulk_viscosity.csv
  double T_max_for_shear = HUGE_VAL;  // drop shear bins above this T
  double T_min_for_shear = 0.0;       // drop shear bins below this T
  int bad_se_rows = 0;           // append rows with se NaN, 0 and < 0 (value absurd) to every table
};

inline cc::Parameters run_parameters(const SyntheticRun& r, const cc::Parameters& c) {
  cc::Parameters p = c;
  p.d = r.d;
  p.g = r.g;
  p.rho_s = r.rho_p;
  p.e_p = r.e_p;
  p.mu_p = r.mu_p;
  p.s_min = 1e-9;
  p.hamaker = r.F_coh_max * 24.0 * p.s_min * p.s_min / r.d;  // F = A d / (24 s^2), eq. (3.25)
  return p;
}

class Generator {
 public:
  Generator(Truth truth, double rel_se, unsigned seed) : truth_(std::move(truth)), rel_(rel_se), rng_(seed) {}

  // Writes <dir>/analysis/<name>/mesh3/{pressure,bulk_viscosity,shear_viscosity,pte_balance}.csv
  void write_run(const fs::path& dir, const SyntheticRun& r, const Perturbation& pert = {}) {
    const fs::path out = dir / "analysis" / r.name / "mesh3";
    const cc::Parameters P = run_parameters(r, truth_.c);
    const bool coh = r.F_coh_max > 0.0;
    analysis::CsvTable pres, bulk, shear, pte;
    pres.title = "synthetic pressure";
    pres.columns = cols({"i_phi", "i_T", "phi", "T", "rho_s", "count", "n_snapshots", "p", "p_se", "p_kin", "p_kin_se",
                         "p_over_rho_s_T", "p_over_rho_s_T_se", "p_over_rho_s_phi_T", "p_over_rho_s_phi_T_se"});
    bulk.title = "synthetic bulk viscosity";
    std::vector<std::string> bc{"i_phi", "i_T", "phi", "T", "rho_s"};
    for (const char* side : {"compaction", "dilation"}) {
      for (const char* s : {"_intercept", "_intercept_se", "_slope", "_slope_se", "_n", "_chi2", "_weighted"}) {
        bc.push_back(std::string(side) + s);
      }
    }
    bulk.columns = cols(bc);
    shear.title = "synthetic shear viscosity";
    shear.columns = cols({"i_phi", "i_T", "phi", "T", "rho_s", "gamma_dot", "count", "n_snapshots", "mu_s", "mu_s_se",
                          "mu_s_cell", "mu_s_cell_se", "p", "p_se", "production", "production_se", "p_over_rho_s_T",
                          "p_over_rho_s_T_se"});
    pte.title = "synthetic pte balance";
    pte.columns = cols({"i_phi", "i_T", "phi", "T", "rho_s", "J_intercept", "J_intercept_se", "J_slope", "J_slope_se",
                        "J_n", "J_chi2", "J_weighted"});
    const double T_ref = std::sqrt(r.T_lo * r.T_hi);
    for (std::size_t i = 0; i < r.phis.size(); ++i) {
      const double phi = r.phis[i];
      for (int k = 0; k < r.n_T; ++k) {
        const double T = r.T_lo * std::pow(r.T_hi / r.T_lo, (k + 0.5) / r.n_T);
        const double ii = static_cast<double>(i), kk = k, rho = r.rho_p;
        // pressure, eqs. (3.4)-(3.6) / (3.28)
        const double p_kin = cc::pressure(phi, T, P);
        const double p = coh ? cc::cohesive_pressure(phi, T, P) : p_kin;
        const double F_d2 = r.F_coh_max / (r.d * r.d);
        const double p_scale = p_kin + F_d2 * (P.alpha_coh1 * phi * phi +
                                               (phi >= P.phi_a ? P.alpha_coh2 * (phi - P.phi_a) * (phi - P.phi_a) / (P.phi_c - phi) : 0.0));
        const double p_se = rel_ * p_scale;
        const double H = p / (rho * T), H_se = rel_ * p_scale / (rho * T);
        pres.rows.push_back({ii, kk, phi, T, rho, 500, 20, noisy(p, p_se), p_se, p_kin, rel_ * p_kin, noisy(H, H_se), H_se,
                             H / phi, H_se / phi});
        // bulk viscosity, eq. (3.8) (optionally with the wrong T exponent)
        const double Tfac = std::pow(T / T_ref, pert.mu_b_T_exponent - 0.5);
        const double mbc = cc::bulk_viscosity(phi, T, -1.0, P) * Tfac, mbd = cc::bulk_viscosity(phi, T, 1.0, P) * Tfac;
        if (pert.bulk_rows == 0 || bulk.rows.size() < pert.bulk_rows) {
          bulk.rows.push_back({ii, kk, phi, T, rho, p, p_se, noisy(mbc, rel_ * mbc), rel_ * mbc, 4, 1.0, 1, p, p_se,
                               noisy(mbd, rel_ * mbd), rel_ * mbd, 4, 1.0, 1});
        }
        // shear viscosity, eqs. (3.10)-(3.13) / (3.32), gammadot = 2 sqrt(T)/d
        const double gd = 2.0 * std::sqrt(T) / r.d;
        cc::Parameters Ps = P;
        if (std::isfinite(pert.shear_phi_c)) Ps.phi_c = pert.shear_phi_c;
        const double mu = coh ? cc::cohesive_shear_viscosity(phi, T, gd, Ps) : cc::shear_viscosity(phi, T, Ps);
        if (T <= pert.T_max_for_shear && T >= pert.T_min_for_shear) {
          shear.rows.push_back({ii, kk, phi, T, rho, gd, 500, 20, noisy(mu, rel_ * mu), rel_ * mu, mu, rel_ * mu, p, p_se,
                                mu * gd * gd, rel_ * mu * gd * gd, H, H_se});
        }
        // PTE: J at div u_s = 0 and its slope, eqs. (3.15)-(3.24) / Table 2 cohesive form
        const double e = coh ? cc::cohesive_restitution(T, P) : cc::effective_restitution(P);
        const double Jg = cc::dissipation_gravitational(phi, T, e, P);
        const double J0 = truth_.alpha_J0 * cc::dissipation_J0(phi, T, e, P);
        double J = std::min(Jg, J0);
        if (coh) J += P.alpha_coh3 * cc::cohesive_excess_shear_stress(phi, T, P) * std::sqrt(T) / r.d;
        const double Ju = cc::dissipation_Ju(phi, T, e, P);
        const double slope = J0 < Jg ? Ju : 0.0;  // J_coll,g does not depend on div u_s
        pte.rows.push_back({ii, kk, phi, T, rho, noisy(J, rel_ * J), rel_ * J, noisy(slope, rel_ * std::abs(Ju)),
                            rel_ * std::abs(Ju), 9, 7.0, 1});
      }
    }
    for (int b = 0; b < pert.bad_se_rows; ++b) {
      const double se = b % 3 == 0 ? nan : (b % 3 == 1 ? 0.0 : -1.0);
      pres.rows.push_back({0, 0, 0.3, 1e-4, 1500, 500, 1, 1e9, se, 1, 1, 1e9, se, 1, 1});
      bulk.rows.push_back({0, 0, 0.3, 1e-4, 1500, 1, 1, 1e9, se, 4, 1, 1, 1, 1, 1e9, se, 4, 1, 1});
      shear.rows.push_back({0, 0, 0.3, 1e-4, 1500, 1, 500, 1, 1e9, se, 1, 1, 1, 1, 1, 1, 1, 1});
      pte.rows.push_back({0, 0, 0.3, 1e-4, 1500, 1e9, se, 1e9, se, 9, 1, 1});
    }
    pres.write(out / "pressure.csv");
    bulk.write(out / "bulk_viscosity.csv");
    shear.write(out / "shear_viscosity.csv");
    pte.write(out / "pte_balance.csv");
  }

  [[nodiscard]] const Truth& truth() const { return truth_; }

 private:
  Truth truth_;
  double rel_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};

  double noisy(double v, double se) { return v + se * normal_(rng_); }
  static std::vector<analysis::CsvColumn> cols(const std::vector<std::string>& names) {
    std::vector<analysis::CsvColumn> c;
    for (const auto& n : names) c.push_back({n, "1"});
    return c;
  }
};

inline void write_index(const fs::path& dir, const std::vector<SyntheticRun>& runs) {
  nlohmann::json j;
  j["profile"] = "synthetic";
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    const double m = r.rho_p * 3.14159265358979 * r.d * r.d * r.d / 6.0;
    const double Bo = r.F_coh_max / (m * r.g);
    nlohmann::json run{{"name", r.name},
                       {"case",
                        {{"Fr_p", 65.0}, {"phi_mean", 0.3}, {"Bo", Bo}, {"drag", "wen_yu"},
                         {"cohesion", Bo > 0 ? "modified" : "off"}, {"d", r.d}, {"rho_p", r.rho_p}, {"g", r.g},
                         {"v_t", 0.2}, {"tau_st", 0.026}, {"A_real", r.F_coh_max * 24e-18 / r.d}, {"e_p", r.e_p},
                         {"mu_p", r.mu_p}, {"mu_g", 1.8e-5}, {"rho_g", 1.3}}},
                       {"info", {{"characteristic", {{"F_coh_max", r.F_coh_max}, {"Bo", Bo}}}}},
                       {"run_dir", "runs/" + r.name},
                       {"analysis", {{{"mesh_d", 3}, {"dir", "analysis/" + r.name + "/mesh3"}}}}};
    if (Bo > 0) run["info"]["modified_cohesion"] = {{"theta", 0.1}};
    j["runs"].push_back(std::move(run));
  }
  fs::create_directories(dir);
  std::ofstream(dir / "index.json") << j.dump(2);
}

// Two non-cohesive runs (Fr_p 65 and 2 x larger d at g/4) and, if `cohesive`, two cohesive
// ones (Bo* ~ 96 and ~ 960 at d = 75 um), written into dir.
inline std::vector<SyntheticRun> standard_runs(bool cohesive) {
  std::vector<SyntheticRun> runs;
  SyntheticRun a;
  a.name = "d75_g9.81";
  runs.push_back(a);
  SyntheticRun b;
  b.name = "d150_g2.45";
  b.d = 150e-6;
  b.g = 2.45;
  runs.push_back(b);
  if (cohesive) {
    for (double F : {3.125e-7, 3.125e-6}) {
      SyntheticRun c;
      c.name = F < 1e-6 ? "coh_Bo96" : "coh_Bo960";
      c.F_coh_max = F;
      c.T_lo = 1e-8;
      c.T_hi = 1e-3;
      c.n_T = 25;
      runs.push_back(c);
    }
  }
  return runs;
}

}  // namespace cgcm::fit::testing
