#include "figures/analysis/cell_fields.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

CellFields compute_cell_fields(const io::Snapshot& snapshot, const MappingMesh& mesh, const CellFieldOptions& options,
                               std::span<const Vec3> u_gas) {
  const std::size_t nc = mesh.n_cells();
  const std::size_t np = snapshot.n_particles();
  if (!u_gas.empty() && u_gas.size() != nc) {
    throw std::invalid_argument("compute_cell_fields: u_gas has " + std::to_string(u_gas.size()) +
                                " values for " + std::to_string(nc) + " cells");
  }
  CellFields f;
  f.n_cells = nc;
  f.cell_volume = mesh.cell_volume();
  const double Vc = f.cell_volume;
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
  f.sigma.assign(nc, Tensor::Zero());

  // 1. Mapping weights w_ic, particle volume, mass and momentum per cell.
  std::vector<std::size_t> offset(np + 1, 0);
  std::vector<CellWeight> weights;
  weights.reserve(np * 8);
  std::vector<CellWeight> one;
  std::vector<Vec3> momentum(nc, Vec3{});
  std::vector<double> volume(nc, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    particle_weights(mesh, options.mapping, snapshot.position[i], snapshot.radius[i], one);
    const double Vp = 4.0 / 3.0 * std::numbers::pi * std::pow(snapshot.radius[i], 3);
    for (const CellWeight& cw : one) {
      f.count[cw.cell] += cw.weight;
      f.mass[cw.cell] += cw.weight * snapshot.mass[i];
      volume[cw.cell] += cw.weight * Vp;
      momentum[cw.cell] += (cw.weight * snapshot.mass[i]) * snapshot.velocity[i];
      weights.push_back(cw);
    }
    offset[i + 1] = weights.size();
  }
  for (std::size_t c = 0; c < nc; ++c) {
    f.phi[c] = volume[c] / Vc;
    if (f.mass[c] > 0.0) {
      f.u_s[c] = (1.0 / f.mass[c]) * momentum[c];
      f.rho_s[c] = f.mass[c] / volume[c];
    }
  }

  // 2. Fluctuations about u_s interpolated to the particle centre: trilinear from the cell
  //    centres, renormalised over the stencil cells that hold particles (an empty cell has
  //    no u_s); if all 8 are empty, the particle's own cells (its weights) are used.
  std::vector<double> tsum(nc, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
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
    const Tensor cc = outer(ci, ci);
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) {
      const double wm = weights[k].weight * snapshot.mass[i];
      f.sigma_kin[weights[k].cell] += wm * cc;
      tsum[weights[k].cell] += wm * norm2(ci);
    }
  }

  // 3. Contact/cohesion virial r_ij (x) f_ij and contacts per particle.
  std::vector<double> z(np, 0.0);
  auto locate = [&](std::uint32_t id) {
    auto it = std::lower_bound(snapshot.id.begin(), snapshot.id.end(), id);
    if (it == snapshot.id.end() || *it != id) {
      throw std::invalid_argument("compute_cell_fields: contact names particle id " + std::to_string(id) +
                                  " not in the snapshot");
    }
    return static_cast<std::size_t>(it - snapshot.id.begin());
  };
  const io::ContactList& cl = snapshot.contacts;
  for (std::size_t p = 0; p < cl.size(); ++p) {
    const std::size_t i = locate(cl.id_i[p]);
    const std::size_t j = locate(cl.id_j[p]);
    if (cl.in_contact[p] != 0) {
      z[i] += 1.0;
      z[j] += 1.0;
    }
    const Tensor X = outer(cl.branch[p], cl.force_normal[p] + cl.force_tangential[p]);
    if (options.pair_split == PairSplit::half_half) {
      for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) f.sigma_col[weights[k].cell] += (0.5 * weights[k].weight) * X;
      for (std::size_t k = offset[j]; k < offset[j + 1]; ++k) f.sigma_col[weights[k].cell] += (0.5 * weights[k].weight) * X;
      ++f.pairs_used;
    } else {
      const std::size_t ci = mesh.cell_of(snapshot.position[i]);
      if (ci == mesh.cell_of(snapshot.position[j])) {
        f.sigma_col[ci] += X;
        ++f.pairs_used;
      } else {
        ++f.pairs_dropped;
      }
    }
  }
  std::vector<double> zsum(nc, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t k = offset[i]; k < offset[i + 1]; ++k) zsum[weights[k].cell] += weights[k].weight * z[i];
  }

  for (std::size_t c = 0; c < nc; ++c) {
    f.sigma_kin[c] /= Vc;
    f.sigma_col[c] /= Vc;
    f.sigma[c] = f.sigma_kin[c] + f.sigma_col[c];
    if (f.mass[c] > 0.0) {
      f.T[c] = tsum[c] / (3.0 * f.mass[c]);
      f.Z[c] = zsum[c] / f.count[c];
      if (!u_gas.empty()) f.u_slip[c] = norm(u_gas[c] - f.u_s[c]);
    }
  }

  // 4. Gradients by central differences, (grad u)_ab = d u_b / d x_a.
  f.gradient_valid.assign(nc, 0);
  f.grad_u.assign(nc, nan_tensor());
  f.S.assign(nc, nan_tensor());
  f.div_u.assign(nc, nan);
  f.gamma_dot.assign(nc, nan);
  f.production.assign(nc, nan);
  f.mu_s_num.assign(nc, nan);
  f.mu_s_den.assign(nc, nan);
  f.mu_s.assign(nc, nan);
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
  }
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
