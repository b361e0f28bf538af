#include "figures/analysis/cell_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cgcm::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Tensor outer(const Vec3& a, const Vec3& b) {
  Tensor t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t(r, c) = a[r] * b[c];
  }
  return t;
}

Tensor nan_tensor() { return Tensor::Constant(nan); }

// Every particle's mapping weights w_ic, flattened: particle i's are weights[offset[i] ..
// offset[i + 1]).
struct ParticleWeights {
  std::vector<std::size_t> offset;
  std::vector<CellWeight> weights;
};

// The fields sized for nc cells: sums at 0, the per-cell means NaN until a cell has mass.
void allocate_fields(CellFields& f, std::size_t nc, double cell_volume) {
  f.n_cells = nc;
  f.cell_volume = cell_volume;
  f.count.assign(nc, 0.0);
  f.mass.assign(nc, 0.0);
  f.phi.assign(nc, 0.0);
  f.rho_s.assign(nc, nan);
  f.T.assign(nc, nan);
  f.Z.assign(nc, nan);
  f.u_slip.assign(nc, nan);
  f.u_s.assign(nc, Vec3{});
  f.sigma_kin.assign(nc, Tensor::Zero());
  f.sigma_col.assign(nc, Tensor::Zero());
  f.sigma_gap.assign(nc, Tensor::Zero());
  f.sigma.assign(nc, Tensor::Zero());
  f.gas_work.assign(nc, 0.0);
}

// 1. Mapping weights w_ic, particle volume, mass and momentum per cell; phi_c, u_s,c, rho_s,c.
ParticleWeights map_particles(const io::Snapshot& snapshot, const MappingMesh& mesh, Mapping mapping, CellFields& f) {
  const std::size_t nc = f.n_cells, np = snapshot.n_particles();
  ParticleWeights pw;
  pw.offset.assign(np + 1, 0);
  pw.weights.reserve(np * 8);
  std::vector<CellWeight> one;
  std::vector<Vec3> momentum(nc, Vec3{});
  std::vector<double> volume(nc, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    particle_weights(mesh, mapping, snapshot.position[i], snapshot.radius[i], one);
    const double Vp = 4.0 / 3.0 * std::numbers::pi * std::pow(snapshot.radius[i], 3);
    for (const CellWeight& cw : one) {
      f.count[cw.cell] += cw.weight;
      f.mass[cw.cell] += cw.weight * snapshot.mass[i];
      volume[cw.cell] += cw.weight * Vp;
      momentum[cw.cell] += (cw.weight * snapshot.mass[i]) * snapshot.velocity[i];
      pw.weights.push_back(cw);
    }
    pw.offset[i + 1] = pw.weights.size();
  }
  for (std::size_t c = 0; c < nc; ++c) {
    f.phi[c] = volume[c] / f.cell_volume;
    if (f.mass[c] > 0.0) {
      f.u_s[c] = (1.0 / f.mass[c]) * momentum[c];
      f.rho_s[c] = f.mass[c] / volume[c];
    }
  }
  return pw;
}

// 2. Fluctuations about u_s interpolated to the particle centre: trilinear from the cell
//    centres, renormalised over the stencil cells that hold particles (an empty cell has
//    no u_s); if all 8 are empty, the particle's own cells (its weights) are used. Adds
//    w_ic m_i c_i (x) c_i to sigma_kin (not yet / V_c), stores c_i and returns sum_i w_ic m_i |c_i|^2.
std::vector<double> kinetic_sums(const io::Snapshot& snapshot, const MappingMesh& mesh, const ParticleWeights& pw,
                                 CellFields& f, std::vector<Vec3>& c) {
  const auto& [offset, weights] = pw;
  std::vector<double> tsum(f.n_cells, 0.0);
  c.assign(snapshot.n_particles(), Vec3{});
  for (std::size_t i = 0; i < snapshot.n_particles(); ++i) {
    const Stencil st = mesh.trilinear(snapshot.position[i]);
    Vec3 u{};
    double wsum = 0.0;
    for (std::size_t k = 0; k < 8; ++k) {
      if (f.mass[st.cell[k]] > 0.0) {
        u += st.weight[k] * f.u_s[st.cell[k]];
        wsum += st.weight[k];
      }
    }
    if (wsum > 1e-12) {
      u = (1.0 / wsum) * u;
    } else {
      ++f.particles_interpolation_fallback;
      u = Vec3{};
      for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) u += weights[k].weight * f.u_s[weights[k].cell];
    }
    const Vec3 ci = snapshot.velocity[i] - u;
    c[i] = ci;
    const Tensor cc = outer(ci, ci);
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) {
      const double wm = weights[k].weight * snapshot.mass[i];
      f.sigma_kin[weights[k].cell] += wm * cc;
      tsum[weights[k].cell] += wm * norm2(ci);
    }
  }
  return tsum;
}

// The snapshot index of particle `id` (snapshot ids are sorted).
std::size_t locate(const io::Snapshot& snapshot, std::uint32_t id) {
  auto it = std::lower_bound(snapshot.id.begin(), snapshot.id.end(), id);
  if (it == snapshot.id.end() || *it != id) {
    throw std::invalid_argument("compute_cell_fields: contact names particle id " + std::to_string(id) +
                                " not in the snapshot");
  }
  return static_cast<std::size_t>(it - snapshot.id.begin());
}

// 3. Contact/cohesion virial r_ij (x) f_ij (added to sigma_col, not yet / V_c; split by
//    options.pair_split), contacts per particle and each particle's sum of pair forces;
//    returns sum_i w_ic z_i.
std::vector<double> contact_sums(const io::Snapshot& snapshot, const MappingMesh& mesh, PairSplit pair_split,
                                 const ParticleWeights& pw, CellFields& f, std::vector<Vec3>& pair_force) {
  const auto& [offset, weights] = pw;
  const std::size_t np = snapshot.n_particles();
  std::vector<double> z(np, 0.0);
  pair_force.assign(np, Vec3{});
  const io::ContactList& cl = snapshot.contacts;
  for (std::size_t p = 0; p < cl.size(); ++p) {
    const std::size_t i = locate(snapshot, cl.id_i[p]);
    const std::size_t j = locate(snapshot, cl.id_j[p]);
    if (cl.in_contact[p] != 0) {
      z[i] += 1.0;
      z[j] += 1.0;
    }
    const Vec3 fij = cl.force_normal[p] + cl.force_tangential[p];
    pair_force[i] += fij;
    pair_force[j] -= fij;
    const Tensor X = outer(cl.branch[p], fij);
    const bool gap = cl.in_contact[p] == 0;
    if (pair_split == PairSplit::half_half) {
      for (const std::size_t n : {i, j}) {  // half with each particle's weights
        for (std::size_t k = offset[n]; k < offset[n + 1]; ++k) {
          const Tensor half = (0.5 * weights[k].weight) * X;
          f.sigma_col[weights[k].cell] += half;
          if (gap) f.sigma_gap[weights[k].cell] += half;
        }
      }
      ++f.pairs_used;
    } else {
      const std::size_t ci = mesh.cell_of(snapshot.position[i]);
      if (ci == mesh.cell_of(snapshot.position[j])) {
        f.sigma_col[ci] += X;
        if (gap) f.sigma_gap[ci] += X;
        ++f.pairs_used;
      } else {
        ++f.pairs_dropped;
      }
    }
  }
  std::vector<double> zsum(f.n_cells, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) zsum[weights[k].cell] += weights[k].weight * z[i];
  }
  return zsum;
}

// 4. The gas's work on the fluctuations, sum_i w_ic (f_ext,i - m_i a_c) . c_i (not yet / V_c):
//    f_ext,i = force_i - pair_force_i is what acts on i besides its pairs (gas, gravity), a_c
//    its mass-weighted mean acceleration in the cell, so that uniform accelerations do no work.
void gas_work_sums(const io::Snapshot& snapshot, const ParticleWeights& pw, std::span<const Vec3> c,
                   std::span<const Vec3> pair_force, CellFields& f) {
  const auto& [offset, weights] = pw;
  const std::size_t np = snapshot.n_particles();
  std::vector<Vec3> fe(np), a(f.n_cells, Vec3{});  // f_ext,i; then sum_i w_ic f_ext,i -> a_c
  for (std::size_t i = 0; i < np; ++i) {
    fe[i] = snapshot.force[i] - pair_force[i];
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) a[weights[k].cell] += weights[k].weight * fe[i];
  }
  for (std::size_t cell = 0; cell < f.n_cells; ++cell)
    if (f.mass[cell] > 0.0) a[cell] = (1.0 / f.mass[cell]) * a[cell];
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k)
      f.gas_work[weights[k].cell] += weights[k].weight * dot(fe[i] - snapshot.mass[i] * a[weights[k].cell], c[i]);
}

// The per-cell means of steps 2-4: sigma_kin, sigma_col / V_c (2.15), T_c (2.16), Z_c, u_slip,c.
void cell_means(CellFields& f, const std::vector<double>& tsum, const std::vector<double>& zsum,
                std::span<const Vec3> u_gas) {
  for (std::size_t c = 0; c < f.n_cells; ++c) {
    f.sigma_kin[c] /= f.cell_volume;
    f.sigma_col[c] /= f.cell_volume;
    f.sigma_gap[c] /= f.cell_volume;
    f.gas_work[c] /= f.cell_volume;
    f.sigma[c] = f.sigma_kin[c] + f.sigma_col[c];
    if (f.mass[c] > 0.0) {
      f.T[c] = tsum[c] / (3.0 * f.mass[c]);
      f.Z[c] = zsum[c] / f.count[c];
      if (!u_gas.empty()) f.u_slip[c] = norm(u_gas[c] - f.u_s[c]);
    }
  }
}

// 4. Gradients by central differences, (grad u)_ab = d u_b / d x_a, where the cell and its 6
//    neighbours hold particles; div u, S (3.2), gamma_dot, production (3.14), mu_s (3.9).
void gradients(const MappingMesh& mesh, CellFields& f) {
  const std::size_t nc = f.n_cells;
  f.gradient_valid.assign(nc, 0);
  f.grad_u.assign(nc, nan_tensor());
  f.S.assign(nc, nan_tensor());
  f.div_u.assign(nc, nan);
  f.gamma_dot.assign(nc, nan);
  f.production.assign(nc, nan);
  f.mu_s_num.assign(nc, nan);
  f.mu_s_den.assign(nc, nan);
  f.mu_s.assign(nc, nan);
  f.tau_s.assign(nc, nan);
  f.tau_s_kin.assign(nc, nan);
  f.tau_s_gap.assign(nc, nan);
  const auto& h = mesh.spacing();
  for (std::size_t c = 0; c < nc; ++c) {
    if (!(f.mass[c] > 0.0)) continue;
    bool ok = true;
    Tensor L;
    for (int a = 0; a < 3 && ok; ++a) {
      const std::size_t up = mesh.neighbour(c, a, +1), dn = mesh.neighbour(c, a, -1);
      if (!(f.mass[up] > 0.0) || !(f.mass[dn] > 0.0)) {
        ok = false;
        break;
      }
      const Vec3 du = f.u_s[up] - f.u_s[dn];
      for (int b = 0; b < 3; ++b) L(a, b) = du[b] / (2.0 * h[static_cast<std::size_t>(a)]);
    }
    if (!ok) continue;
    f.gradient_valid[c] = 1;
    f.grad_u[c] = L;
    const double div = L.trace();
    const Tensor S = 0.5 * (L + L.transpose()) - (div / 3.0) * Tensor::Identity();
    f.div_u[c] = div;
    f.S[c] = S;
    f.gamma_dot[c] = std::sqrt(2.0 * (S.array() * S.array()).sum());
    f.production[c] = -(f.sigma[c].array() * L.array()).sum();
    const Tensor tau = -f.sigma[c] + third_trace(f.sigma[c]) * Tensor::Identity();
    const Tensor twoS = 2.0 * S;
    f.mu_s_num[c] = (tau.array() * twoS.array()).sum();
    f.mu_s_den[c] = (twoS.array() * twoS.array()).sum();
    f.mu_s[c] = f.mu_s_den[c] > 0.0 ? f.mu_s_num[c] / f.mu_s_den[c] : nan;
    // The cell's shear stress tau = mu_s,c gamma_dot (sec. 3.2.2): the deviatoric stress
    // projected on the direction of its strain rate, bounded by |tau| as S -> 0. Its bin mean
    // is unbiased for a stress affine in gamma_dot (eq. 3.29's yield term), which the ratio
    // <tau:2S>/<2S:2S> times <gamma_dot> is not (it gives tau_y <gamma_dot>^2/<gamma_dot^2>).
    f.tau_s[c] = f.gamma_dot[c] > 0.0 ? f.mu_s_num[c] / (2.0 * f.gamma_dot[c]) : nan;
    const auto shear_part = [&](const Tensor& s) {  // tau_s of one part of sigma
      const Tensor t = -s + third_trace(s) * Tensor::Identity();
      return f.gamma_dot[c] > 0.0 ? (t.array() * twoS.array()).sum() / (2.0 * f.gamma_dot[c]) : nan;
    };
    f.tau_s_kin[c] = shear_part(f.sigma_kin[c]);
    f.tau_s_gap[c] = shear_part(f.sigma_gap[c]);
  }
}

}  // namespace

CellFields compute_cell_fields(const io::Snapshot& snapshot, const MappingMesh& mesh, const CellFieldOptions& options,
                               std::span<const Vec3> u_gas) {
  const std::size_t nc = mesh.n_cells();
  if (!u_gas.empty() && u_gas.size() != nc) {
    throw std::invalid_argument("compute_cell_fields: u_gas has " + std::to_string(u_gas.size()) +
                                " values for " + std::to_string(nc) + " cells");
  }
  CellFields f;
  allocate_fields(f, nc, mesh.cell_volume());
  const ParticleWeights pw = map_particles(snapshot, mesh, options.mapping, f);
  std::vector<Vec3> c, pair_force;
  const std::vector<double> tsum = kinetic_sums(snapshot, mesh, pw, f, c);
  const std::vector<double> zsum = contact_sums(snapshot, mesh, options.pair_split, pw, f, pair_force);
  if (snapshot.gas) gas_work_sums(snapshot, pw, c, pair_force, f);  // no gas: no gas work (0, not round-off)
  cell_means(f, tsum, zsum, u_gas);
  gradients(mesh, f);
  return f;
}

std::vector<io::FieldView> FieldArrays::views() const {
  std::vector<io::FieldView> v;
  v.reserve(fields.size());
  for (const auto& cf : fields) v.push_back(cf.view());
  return v;
}

FieldArrays field_arrays(const CellFields& f) {
  FieldArrays out;
  const std::size_t nc = f.n_cells;
  auto scalar = [&](std::string name, std::string units, auto value) {
    io::CellField cf{std::move(name), std::move(units), 1, std::vector<double>(nc)};
    for (std::size_t c = 0; c < nc; ++c) cf.values[c] = value(c);
    out.fields.push_back(std::move(cf));
  };
  auto vector = [&](std::string name, std::string units, auto value) {
    io::CellField cf{std::move(name), std::move(units), 3, std::vector<double>(3 * nc)};
    for (std::size_t c = 0; c < nc; ++c) {
      const Vec3 v = value(c);
      for (int a = 0; a < 3; ++a) cf.values[static_cast<std::size_t>(a) + 3 * c] = v[a];
    }
    out.fields.push_back(std::move(cf));
  };
  scalar("phi", "1", [&](std::size_t c) { return f.phi[c]; });
  scalar("N", "1", [&](std::size_t c) { return f.count[c]; });
  scalar("rho_s", "kg/m^3", [&](std::size_t c) { return f.rho_s[c]; });
  vector("u_s", "m/s", [&](std::size_t c) { return f.u_s[c]; });
  scalar("T", "m^2/s^2", [&](std::size_t c) { return f.T[c]; });
  scalar("p", "Pa", [&](std::size_t c) { return third_trace(f.sigma[c]); });
  scalar("p_kin", "Pa", [&](std::size_t c) { return third_trace(f.sigma_kin[c]); });
  vector("sigma_diag", "Pa", [&](std::size_t c) {
    return Vec3{f.sigma[c](0, 0), f.sigma[c](1, 1), f.sigma[c](2, 2)};
  });
  vector("sigma_offdiag", "Pa", [&](std::size_t c) {
    const Tensor s = 0.5 * (f.sigma[c] + f.sigma[c].transpose());
    return Vec3{s(0, 1), s(0, 2), s(1, 2)};
  });
  scalar("div_u_s", "1/s", [&](std::size_t c) { return f.div_u[c]; });
  scalar("gamma_dot", "1/s", [&](std::size_t c) { return f.gamma_dot[c]; });
  scalar("production", "W/m^3", [&](std::size_t c) { return f.production[c]; });
  scalar("mu_s", "Pa s", [&](std::size_t c) { return f.mu_s[c]; });
  scalar("Z", "1", [&](std::size_t c) { return f.Z[c]; });
  scalar("u_slip", "m/s", [&](std::size_t c) { return f.u_slip[c]; });
  scalar("gradient_valid", "1", [&](std::size_t c) { return static_cast<double>(f.gradient_valid[c]); });
  return out;
}

}  // namespace cgcm::analysis
