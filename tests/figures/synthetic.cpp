#include "synthetic.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "closures/cohesive.hpp"
#include "figures/analysis/analyze.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::test {

namespace fs = std::filesystem;
namespace cc = cgcm::closures;
using analysis::Axis;
using analysis::Bin;
using analysis::BinTable;
using analysis::Q;

figures::Case make_case(double d, double g, double phi_mean, double A, const std::string& drag) {
  figures::Case c;
  c.d = d, c.g = g, c.phi_mean = phi_mean, c.A_real = A, c.drag = drag, c.rho_p = 1500.0;
  cc::Parameters p;
  p.d = d, p.g = g, p.hamaker = A;
  // v_t from Table 1's Froude numbers (65 / 286 / 799 at 75 / 150 / 300 um); Beetstra 145 um ~ 270
  const double Fr = d < 1e-4 ? 65.0 : d < 1.47e-4 ? 270.0 : d < 2e-4 ? 286.0 : 799.0;
  c.Fr_p = Fr;
  c.v_t = std::sqrt(Fr * g * d);
  c.tau_st = 1500.0 * d * d / (18 * 1.8e-5);
  c.Bo = A > 0 ? cc::cohesive_force_max(p) / (cc::particle_mass(p) * g) : 0.0;
  c.cohesion = A > 0 ? "modified" : "off";
  return c;
}

std::vector<SynthRun> paper_runs() {
  return {
      {"Fr799_phi0.1", make_case(300e-6, 9.81, 0.1, 0.0)},
      {"Fr65_phi0.1", make_case(75e-6, 9.81, 0.1, 0.0), {3.0, 4.0, 5.0}},
      {"Fr65_phi0.3", make_case(75e-6, 9.81, 0.3, 0.0)},
      {"Fr286_phi0.3", make_case(150e-6, 9.81, 0.3, 0.0), {3.0}, true},
      {"Beetstra_phi0.1", make_case(145e-6, 9.81, 0.1, 0.0, "beetstra")},
      {"Bo960_phi0.3", make_case(75e-6, 9.81, 0.3, 1e-18)},
      {"Bo96_phi0.3", make_case(75e-6, 9.81, 0.3, 1e-19)},
  };
}

namespace {

struct Model {
  cc::Parameters p;
  Wrong w;
  double mesh = 3.0, T_ref = 0.0;
  bool coh = false;

  // Quantities of a homogeneous state at a bin centre.
  std::array<double, analysis::n_quantities> at(double phi, double T, double div, double slip) const {
    std::array<double, analysis::n_quantities> q{};
    auto set = [&q](Q k, double v) { q[static_cast<std::size_t>(k)] = v; };
    const double gd = 1.2 * std::sqrt(T) / p.d;
    double pk = w.ideal_gas_pressure ? p.rho_s * phi * T : cc::pressure(phi, T, p);
    if (coh) {
      const double dp = cc::cohesive_pressure(phi, T, p) - cc::pressure(phi, T, p);
      pk += w.cohesive_sign_flip ? -dp : dp;
    }
    if (!w.no_mesh_trend) pk *= 1.0 - 0.06 * (mesh - 3.0);
    cc::Parameters pb = p;
    if (w.mu_b_symmetric) pb.alpha_mub_com = pb.alpha_mub_dil;
    double trace = pk - cc::bulk_viscosity(phi, T, div, pb) * div;
    if (w.curved_trace) trace += 3.0 * cc::bulk_viscosity(phi, T, 1.0, pb) * p.d * div * div / std::sqrt(T);
    double mu;
    if (w.mu_s_linear_T) {
      mu = cc::shear_viscosity_collisional(phi, T_ref, p) * T / T_ref;
    } else {
      mu = cc::shear_viscosity(phi, T, p);
    }
    if (coh) {
      const double ex = w.yield_not_weakened ? cc::yield_stress(phi, p) : cc::cohesive_excess_shear_stress(phi, T, p);
      mu += ex / gd;
    }
    double J;
    if (coh) {
      J = cc::cohesive_dissipation(phi, T, div, gd, p);
    } else if (w.no_gravity_regime_J) {
      J = cc::dissipation_collisional(phi, T, div, cc::effective_restitution(p), p);
    } else {
      J = cc::dissipation(phi, T, div, p);
    }
    const double a = 0.3 * (0.6 - phi), b = w.sigma_xx_ne_yy ? 0.15 : 0.0;
    const double TZ = 10.0 * figures::crossover_T_J(phi, p);
    double Z = 6.0 * phi / (phi + 0.15) / (1.0 + T / TZ);
    if (w.Z_rises_with_T) Z *= (1.0 + T / TZ) * (1.0 + T / TZ);
    set(Q::phi, phi);
    set(Q::T, T);
    set(Q::div_u, div);
    set(Q::u_slip, slip);
    set(Q::rho_s, p.rho_s);
    set(Q::p, trace);
    set(Q::p_kin, p.rho_s * phi * T);
    set(Q::rho_phi_T, p.rho_s * phi * T);
    set(Q::sigma_xx, trace * (1 - a + b));
    set(Q::sigma_yy, trace * (1 - a - b));
    set(Q::sigma_zz, trace * (1 + 2 * a));
    set(Q::production, J);
    set(Q::gamma_dot, gd);
    set(Q::mu_s_num, mu * gd * gd);
    set(Q::mu_s_den, gd * gd);
    set(Q::mu_s, mu);
    set(Q::Z, Z);
    return q;
  }
};

// Exact quantities: phi, T, div, slip, rho_s (the bin coordinates) get no noise.
bool exact(std::size_t k) {
  const Q q = static_cast<Q>(k);
  return q == Q::phi || q == Q::T || q == Q::div_u || q == Q::u_slip || q == Q::rho_s || q == Q::gamma_dot ||
         q == Q::mu_s_den;
}

BinTable table(const std::vector<Axis>& axes, const Model& m, const SynthOptions& o, std::mt19937& rng,
               std::size_t phi_from, std::size_t phi_to) {
  BinTable t;
  t.axes = axes;
  t.min_count = 100;
  std::normal_distribution<double> n01(0.0, 1.0);
  const std::size_t n3 = axes.size() > 2 ? axes[2].n : 1;
  for (std::size_t i = phi_from; i < phi_to; ++i) {
    for (std::size_t j = 0; j < axes[1].n; ++j) {
      for (std::size_t l = 0; l < n3; ++l) {
        Bin b;
        b.index = {i, j};
        if (axes.size() > 2) b.index.push_back(l);
        const double phi = 0.5 * (axes[0].lower(i) + axes[0].upper(i));
        const double T = std::sqrt(axes[1].lower(j) * axes[1].upper(j));
        double div = 0.0, slip = 0.0;
        if (axes.size() > 2) {
          const double c = 0.5 * (axes[2].lower(l) + axes[2].upper(l));
          (axes[2].q == Q::div_u ? div : slip) = c;
        }
        const auto q = m.at(phi, T, div, slip);
        b.n_snapshots = static_cast<std::size_t>(o.snapshots);
        b.count = 15 * b.n_snapshots;
        for (int s = 0; s < o.snapshots; ++s) {
          auto qs = q;
          for (std::size_t k = 0; k < qs.size(); ++k) {
            if (!exact(k)) qs[k] *= 1.0 + o.noise * n01(rng);
          }
          b.snapshot_means.push_back(qs);
          b.snapshot_counts.push_back(15);
        }
        for (std::size_t k = 0; k < analysis::n_quantities; ++k) {
          std::vector<double> v;
          for (const auto& sm : b.snapshot_means) v.push_back(sm[k]);
          b.stat[k] = analysis::mean_and_se(v);
          b.stat[k].pooled = b.stat[k].mean;
        }
        t.bins.push_back(std::move(b));
      }
    }
  }
  // A few sparse bins at high phi, dropped as cgcm-analyze would.
  for (std::size_t j = 0; j < axes[1].n; j += 4) {
    Bin b;
    b.index = {phi_to, j};
    if (axes.size() > 2) b.index.push_back(0);
    b.count = 40;
    b.n_snapshots = 3;
    t.dropped.push_back(b);
  }
  return t;
}

}  // namespace

fs::path write_synthetic_index(const fs::path& dir, const std::vector<SynthRun>& runs, const SynthOptions& opt) {
  fs::create_directories(dir);
  std::mt19937 rng(opt.seed);
  nlohmann::json idx;
  idx["profile"] = "synthetic";
  idx["runs"] = nlohmann::json::array();
  for (const SynthRun& r : runs) {
    Model m;
    m.p.d = r.c.d, m.p.g = r.c.g, m.p.hamaker = r.c.A_real, m.p.rho_s = r.c.rho_p;
    m.w = opt.wrong;
    m.coh = r.c.A_real > 0;
    const double TJ = figures::crossover_T_J(0.3, m.p);
    const double T_lo = TJ * 1e-2, T_hi = TJ * 1e2;
    m.T_ref = TJ;
    nlohmann::json jr;
    jr["name"] = r.name;
    jr["case"] = {{"Fr_p", r.c.Fr_p}, {"phi_mean", r.c.phi_mean}, {"Bo", r.c.Bo},     {"drag", r.c.drag},
                  {"cohesion", r.c.cohesion}, {"d", r.c.d}, {"rho_p", r.c.rho_p}, {"g", r.c.g},
                  {"v_t", r.c.v_t}, {"tau_st", r.c.tau_st}, {"A_real", r.c.A_real}, {"e_p", r.c.e_p},
                  {"mu_p", r.c.mu_p}, {"mu_g", r.c.mu_g}, {"rho_g", r.c.rho_g}};
    jr["info"] = {{"characteristic", {{"F_coh_max", cc::cohesive_force_max(m.p)}}}};
    jr["run_dir"] = "runs/" + r.name;
    jr["analysis"] = nlohmann::json::array();
    for (double mesh : r.meshes) {
      m.mesh = mesh;
      analysis::AnalysisResult res;
      res.options.cells_per_d = mesh;
      res.options.min_count = 100;
      analysis::RunSource src;
      src.dir = dir / "runs" / r.name;
      for (int s = 0; s < opt.snapshots; ++s) src.snapshots.push_back(src.dir / ("hdf5/snapshot_" + std::to_string(s) + ".h5"));
      src.mesh_n = {20, 20, 80};
      src.mesh_spacing = {mesh * r.c.d, mesh * r.c.d, mesh * r.c.d};
      res.runs.push_back(src);
      res.n_snapshots = static_cast<std::size_t>(opt.snapshots);
      res.diameter = r.c.d;
      res.mesh_n = src.mesh_n;
      res.mesh_spacing = src.mesh_spacing;
      const Axis phi_axis{Q::phi, 0.0, 0.63, 21, false};
      const Axis T_axis{Q::T, T_lo, T_hi, 20, true};
      const double dm = 0.3 * std::sqrt(TJ) / r.c.d;
      const Axis div_axis{Q::div_u, -dm, dm, 9, false};
      const Axis slip_axis{Q::u_slip, 0.0, 0.6 * r.c.v_t, 3, false};
      res.phi_T = table({phi_axis, T_axis}, m, opt, rng, 3, 19);
      res.phi_T_div = table({phi_axis, T_axis, div_axis}, m, opt, rng, 3, 19);
      if (r.slip) res.phi_T_slip = table({phi_axis, T_axis, slip_axis}, m, opt, rng, 3, 19);
      res.div_groups = analysis::extract_div_groups(res.phi_T_div);
      res.shear = analysis::extract_shear(res.phi_T);
      const std::string rel = "analysis/" + r.name + "/mesh" + std::to_string(static_cast<int>(mesh));
      analysis::write_tables(res, dir / rel);
      jr["analysis"].push_back({{"mesh_d", mesh}, {"dir", rel}});
    }
    idx["runs"].push_back(jr);
  }
  const fs::path file = dir / "index.json";
  std::ofstream(file) << idx.dump(2) << "\n";
  return file;
}

}  // namespace cgcm::test
