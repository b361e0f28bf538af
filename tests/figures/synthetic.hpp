#pragma once
// Synthetic analysis tables for the figure tests: per-bin snapshot means generated from the
// closures of Table 2 (or from a deliberately wrong model) with Gaussian noise of a stated
// relative size, written by cgcm-analyze's own write_tables (same files, same columns), and
// an index.json that lists them (reproduce/profiles/README.md).
#include <filesystem>
#include <string>
#include <vector>

#include "figures/panels/figure.hpp"

namespace cgcm::test {

struct Wrong {  // every flag replaces one closure by a wrong one
  bool ideal_gas_pressure = false;   // p = rho_s phi T (H = phi)
  bool mu_s_linear_T = false;        // mu_s proportional to T at every T
  bool mu_b_symmetric = false;       // alpha_mub = 1 for compaction too
  bool no_gravity_regime_J = false;  // production = J_coll,c only (no T^2 regime)
  bool sigma_xx_ne_yy = false;       // sigma_xx / sigma_yy = 1.35
  bool no_mesh_trend = false;        // p/(rho_s T) the same on every mapping mesh
  bool cohesive_sign_flip = false;   // p - rho_s H T = +(eq. 3.26/3.27 correction)
  bool yield_not_weakened = false;   // excess shear stress tau_y instead of tau_y W(x)/x
  bool Z_rises_with_T = false;
  bool curved_trace = false;         // (1/3) tr sigma quadratic in div u_s
};

struct SynthRun {
  std::string name;
  figures::Case c;
  std::vector<double> meshes{3.0};
  bool slip = false;  // write bins_phi_T_uslip.csv
};

// The runs of figures 2-21: Fr 799/65/286 non-cohesive, Beetstra, Bo* 960 and 96.
[[nodiscard]] std::vector<SynthRun> paper_runs();
[[nodiscard]] figures::Case make_case(double d, double g, double phi_mean, double A, const std::string& drag = "wen_yu");

struct SynthOptions {
  Wrong wrong;
  double noise = 0.03;  // relative sd of one snapshot mean
  int snapshots = 10;
  unsigned seed = 12345;
};

// Writes DIR/index.json and DIR/analysis/<run>/mesh<k>/*.csv; returns the index path.
std::filesystem::path write_synthetic_index(const std::filesystem::path& dir, const std::vector<SynthRun>& runs,
                                            const SynthOptions& opt);

}  // namespace cgcm::test
