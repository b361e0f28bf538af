// cgcm-closure-curves --out DIR: the model lines of Table 2 that figures 3-17 draw, in the
// paper's scaled variables, plus Table 1 computed beside the printed values. One CSV per
// panel; '#' lines say what each column is, its units and the equation it comes from.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/os.h>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "closures/cohesive.hpp"
#include "closures/lambert_w.hpp"
#include "closures/lun1984.hpp"
#include "closures/non_cohesive.hpp"
#include "solver/physics/characteristic_scales.hpp"

namespace cc = cgcm::closures;
namespace fs = std::filesystem;

namespace {

struct Column {
  std::string name;  // header
  std::function<double(double)> f;
};

// Writes x from lo to hi (n points, linear or log) and each column.
void write_curve(const fs::path& file, const std::string& comment, const std::string& xname, double lo, double hi, int n,
                 bool log_x, const std::vector<Column>& cols) {
  auto out = fmt::output_file(file.string());
  out.print("# {}\n", comment);
  out.print("{}", xname);
  for (const auto& c : cols) out.print(",{}", c.name);
  out.print("\n");
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    const double x = log_x ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
    out.print("{:.8g}", x);
    for (const auto& c : cols) out.print(",{:.10g}", c.f(x));
    out.print("\n");
  }
}

void write_table1(const fs::path& file) {
  auto out = fmt::output_file(file.string());
  out.print("# Table 1 characteristic quantities: computed by cgcm (solver/physics/characteristic_scales) and printed\n");
  out.print("# units: tau_st [s], v_t [m/s], others dimensionless; printed = NaN where Table 1 prints nothing\n");
  out.print("case,d_m,g_m_s2,A_J,tau_st,tau_st_printed,v_t,v_t_printed,Fr_p,Fr_p_printed,Re_p,Re_p_printed,St_p,"
            "St_p_printed,Bo,Bo_printed\n");
  for (const auto& c : cgcm::physics::table1_cases()) {
    const auto s = cgcm::physics::characteristic_scales(c.inputs);
    auto pv = [](const auto& o) { return o ? o->value : std::nan(""); };
    out.print("{},{:g},{:g},{:g},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g}\n", c.name,
              c.inputs.d, c.inputs.g, c.inputs.hamaker, s.tau_st, pv(c.tau_st), s.v_t, pv(c.v_t), s.froude, pv(c.froude),
              s.reynolds, pv(c.reynolds), s.stokes, pv(c.stokes), s.bond, pv(c.bond));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the Table 2 model curves and Table 1 as CSV"};
  std::string out_dir = "reproduce/output/closures";
  app.add_option("--out", out_dir, "output folder");
  CLI11_PARSE(app, argc, argv);
  fs::create_directories(out_dir);
  const fs::path dir(out_dir);

  cc::Parameters p;  // Table 1/2 defaults: d = 75 um, g = 9.81, e_p = 0.9, mu_p = 0.5
  const double T = 1.0;  // the scaled quantities below are independent of T by construction
  const double rdT = p.rho_s * p.d * std::sqrt(T);
  const double phi_hi = 0.6;
  const int n = 241;

  write_curve(dir / "fig03b_pressure.csv", "Fig. 3(b) dashed line: p/(rho_s T) = H(phi), eq. (3.5); Lun et al. (1984)",
              "phi", 0.0, phi_hi, n, false,
              {{"p_over_rhoT_eq3.5", [&](double f) { return cc::pressure(f, T, p) / (p.rho_s * T); }},
               {"p_over_rhoT_lun1984", [&](double f) { return cc::lun1984::pressure(f, T, p) / (p.rho_s * T); }}});
  write_curve(dir / "fig05b_bulk_viscosity.csv",
              "Fig. 5(b): mu_b/(rho_s d sqrt(T)), eq. (3.8), alpha_mub = 1.5 (compaction, solid) and 1 (dilation, dashed)",
              "phi", 0.0, phi_hi, n, false,
              {{"mub_scaled_compaction", [&](double f) { return cc::bulk_viscosity(f, T, -1.0, p) / rdT; }},
               {"mub_scaled_dilation", [&](double f) { return cc::bulk_viscosity(f, T, 1.0, p) / rdT; }}});
  write_curve(dir / "fig07a_shear_viscosity_high_T.csv",
              "Fig. 7(a) dashed line: mu_s,c/(rho_s d sqrt(T)), eq. (3.10), alpha_0 = 1.6; Lun et al. (1984) for "
              "reference. The Chialvo & Sundaresan (2013) dotted line is not drawn: see README",
              "phi", 0.0, phi_hi, n, false,
              {{"mus_c_scaled_eq3.10", [&](double f) { return cc::shear_viscosity_collisional(f, T, p) / rdT; }},
               {"mus_scaled_lun1984", [&](double f) { return cc::lun1984::shear_viscosity(f, T, p) / rdT; }}});
  write_curve(dir / "fig07b_shear_viscosity_low_T.csv",
              "Fig. 7(b) dashed line: mu_s,g/(rho_s T sqrt(d/g)) = alpha_mus_g g0 phi^2, eq. (3.12)", "phi", 0.0, phi_hi,
              n, false,
              {{"mus_g_scaled_eq3.12",
                [&](double f) { return cc::shear_viscosity_gravitational(f, T, p) / (p.rho_s * T * std::sqrt(p.d / p.g)); }}});
  const double e = cc::effective_restitution(p);
  write_curve(dir / "fig09a_J0.csv", "Figs. 9(a), 10(a) dashed line: J_0 d/(rho_s T^1.5), eq. (3.15), e = e_eff", "phi", 0.0,
              phi_hi, n, false,
              {{"J0_scaled_eq3.15", [&](double f) { return cc::dissipation_J0(f, T, e, p) * p.d / (p.rho_s * T * std::sqrt(T)); }}});
  write_curve(dir / "fig09b_Jcoll_g.csv", "Fig. 9(b) dashed line: J_coll,g d^2/(rho_s T^2 sqrt(d/g)), eq. (3.22)", "phi", 0.0,
              phi_hi, n, false,
              {{"Jg_scaled_eq3.22", [&](double f) {
                  return cc::dissipation_gravitational(f, T, e, p) * p.d * p.d / (p.rho_s * T * T * std::sqrt(p.d / p.g));
                }}});
  write_curve(dir / "fig10b_Ju.csv", "Fig. 10(b) dashed line: J_u/(rho_s T), eq. (3.19), alpha_Ju = 3.5", "phi", 0.0, phi_hi,
              n, false, {{"Ju_scaled_eq3.19", [&](double f) { return cc::dissipation_Ju(f, T, e, p) / (p.rho_s * T); }}});

  cc::Parameters q = p;
  q.hamaker = 1e-18;
  const double Fd2 = cc::cohesive_force_max(q) / (q.d * q.d);
  write_curve(dir / "fig14_cohesive_pressure.csv",
              "Fig. 14: (d^2/F_coh^max)(p - rho_s H T), eq. (3.26) for phi < phi_a, eq. (3.27) above (T-independent)",
              "phi", 0.0, phi_hi, n, false,
              {{"excess_pressure_scaled", [&](double f) { return (cc::cohesive_pressure(f, T, q) - cc::pressure(f, T, q)) / Fd2; }}});
  write_curve(dir / "fig16b_yield_stress.csv",
              "Fig. 16(b) solid line: (d^2/F_coh^max) tau_y = f_phi(phi)/(phi_c - phi), eq. (3.31)", "phi", 0.0, phi_hi, n,
              false, {{"tau_y_scaled_eq3.31", [&](double f) { return cc::yield_stress(f, q) / Fd2; }}});
  write_curve(dir / "lambert_w.csv", "Lambert W0: exact (closures/lambert_w) vs the Winitzki approximation the paper quotes",
              "x", 1e-6, 1e12, 361, true,
              {{"W_exact", [](double x) { return cc::lambert_w0(x); }},
               {"W_winitzki", [](double x) { return cc::lambert_w0_winitzki(x); }},
               {"relative_error", [](double x) { return cc::lambert_w0_winitzki(x) / cc::lambert_w0(x) - 1.0; }}});
  write_table1(dir / "table1.csv");
  std::cout << "cgcm-closure-curves: wrote " << dir.string() << "\n";
  return 0;
}
