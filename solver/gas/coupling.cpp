#include "solver/gas/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cgcm::gas {

namespace {
constexpr std::size_t u(int d) { return static_cast<std::size_t>(d); }
}  // namespace

TwoWayCoupling::TwoWayCoupling(const Grid& grid, CouplingParams params) : grid_(grid), params_(params) {
  const std::size_t n = grid_.cells();
  fields_.eps_cell.assign(n, 1.0);
  fields_.eps_face = make_face_field(grid_, 1.0);
  fields_.drag_coefficient = make_face_field(grid_);
  fields_.drag_source = make_face_field(grid_);
  phi_c_.assign(n, 0.0);
}

void TwoWayCoupling::map(const ParticleView& p, const GasSolver& gas) {
  const Grid& g = grid_;
  if (gas.grid().dims() != g.dims() || gas.grid().h() != g.h()) throw std::invalid_argument("TwoWayCoupling::map: grid mismatch");
  const std::size_t np = p.size();
  if (p.v.size() != np || p.radius.size() != np || p.mass.size() != np)
    throw std::invalid_argument("TwoWayCoupling::map: particle arrays of different lengths");
  const std::size_t n = g.cells();
  const double inv_vc = 1.0 / g.cell_volume();
  const MappingKernel kern = params_.kernel;
  const auto& ug = gas.velocity();
  const double rho_g = gas.params().gas.rho, mu_g = gas.params().gas.mu;

  x_.assign(p.x.begin(), p.x.end());
  v_.assign(p.v.begin(), p.v.end());
  vol_.resize(np);
  gamma_.resize(np);
  eps_p_.resize(np);
  u_old_.resize(np);

  // phi on the cell centres and on each face family, eq. (2.13)'s 1 - eps
  std::fill(phi_c_.begin(), phi_c_.end(), 0.0);
  FaceField phi_f = make_face_field(g);
  double vsum = 0.0, msum = 0.0;
  for (std::size_t i = 0; i < np; ++i) {
    const double r = p.radius[i];
    vol_[i] = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    vsum += vol_[i];
    msum += p.mass[i];
    const double q = vol_[i] * inv_vc;
    const std::array<Stencil3D, 4> st = stencils_all(g, x_[i], kern);
    st[kCellCentre].scatter(phi_c_, q);
    for (int d = 0; d < 3; ++d) st[u(d)].scatter(phi_f[u(d)], q);
  }
  particle_volume_ = vsum;
  for (std::size_t c = 0; c < n; ++c) fields_.eps_cell[c] = 1.0 - phi_c_[c];
  for (int d = 0; d < 3; ++d)
    for (std::size_t c = 0; c < n; ++c) fields_.eps_face[u(d)][c] = 1.0 - phi_f[u(d)][c];
  fields_.mixture_density = rho_g * (1.0 - vsum / g.volume()) + msum / g.volume();

  // drag coefficients at the particles and their mapped sums
  auto& K = fields_.drag_coefficient;
  auto& S = fields_.drag_source;
  for (int d = 0; d < 3; ++d) {
    std::fill(K[u(d)].begin(), K[u(d)].end(), 0.0);
    std::fill(S[u(d)].begin(), S[u(d)].end(), 0.0);
  }
  for (std::size_t i = 0; i < np; ++i) {
    const std::array<Stencil3D, 4> sf = stencils_all(g, x_[i], kern);
    const double eps = 1.0 - sf[kCellCentre].gather(phi_c_);
    Vec3d uo{};
    double slip2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      uo[u(d)] = sf[u(d)].gather(ug[u(d)]);
      const double w = uo[u(d)] - v_[i][u(d)];
      slip2 += w * w;
    }
    physics::DragState s;
    s.d = 2.0 * p.radius[i];
    s.eps = eps;
    s.slip = std::sqrt(slip2);
    s.rho_g = rho_g;
    s.mu_g = mu_g;
    const double gam = params_.drag.coefficient(s);  // clamps eps to the law's floor itself
    gamma_[i] = gam;
    eps_p_[i] = eps;
    u_old_[i] = uo;
    for (int d = 0; d < 3; ++d) {
      const double k = gam * inv_vc, sd = gam * (v_[i][u(d)] - uo[u(d)]) * inv_vc;
      auto& kd = K[u(d)];
      auto& s_d = S[u(d)];
      sf[u(d)].for_each([&](std::size_t c, double w) {
        kd[c] += w * k;
        s_d[c] += w * sd;
      });
    }
  }
  for (int d = 0; d < 3; ++d)
    for (std::size_t c = 0; c < n; ++c) S[u(d)][c] += K[u(d)][c] * ug[u(d)][c];
}

void TwoWayCoupling::initialize(const ParticleView& p, GasSolver& gas) {
  map(p, gas);
  gas.set_void_fraction(fields_.eps_cell, fields_.eps_face);
}

void TwoWayCoupling::particle_forces(const GasSolver& gas, std::span<Vec3d> force) const {
  const Grid& g = grid_;
  const std::size_t np = x_.size();
  if (force.size() != np) throw std::invalid_argument("TwoWayCoupling::particle_forces: force span has the wrong length");
  const std::size_t n = g.cells();
  FaceField gp = make_face_field(g);
  for (int d = 0; d < 3; ++d)
    for (std::size_t c = 0; c < n; ++c) gp[u(d)][c] = gas.pressure_gradient(d, c);
  const auto& ug = gas.velocity();
  const Vec3d& gv = gas.params().gravity;
  const double rho_bar = gas.mixture_density();
  for (std::size_t i = 0; i < np; ++i) {
    Vec3d f{};
    const std::array<Stencil3D, 4> st = stencils_all(g, x_[i], params_.kernel);
    for (int d = 0; d < 3; ++d) {
      const Stencil3D& s = st[u(d)];
      const double grad_p = s.gather(gp[u(d)]) + rho_bar * gv[u(d)];  // grad p_g, §2.2
      const double ugi = s.gather(ug[u(d)]);
      f[u(d)] = -vol_[i] * grad_p + gamma_[i] * (ugi - v_[i][u(d)]);   // f_{g->p} = -V_p grad p_g + f_d
    }
    force[i] = f;
  }
}

GasStepStats TwoWayCoupling::step(const ParticleView& p, GasSolver& gas, double dt, std::span<Vec3d> force) {
  map(p, gas);
  const GasStepStats st = gas.step(dt, &fields_);
  particle_forces(gas, force);
  return st;
}

Vec3d TwoWayCoupling::gas_velocity_at(const GasSolver& gas, const Vec3d& x) const {
  Vec3d r{};
  for (int d = 0; d < 3; ++d) r[u(d)] = stencil(grid_, d, x, params_.kernel).gather(gas.velocity()[u(d)]);
  return r;
}

double TwoWayCoupling::void_fraction_at(const Vec3d& x) const {
  return 1.0 - stencil(grid_, kCellCentre, x, params_.kernel).gather(phi_c_);
}

Vec3d TwoWayCoupling::pressure_gradient_at(const GasSolver& gas, const Vec3d& x) const {
  Vec3d r{};
  for (int d = 0; d < 3; ++d) {
    const Stencil3D s = stencil(grid_, d, x, params_.kernel);
    double acc = 0.0;
    s.for_each([&](std::size_t c, double w) { acc += w * gas.pressure_gradient(d, c); });
    r[u(d)] = acc + gas.mixture_density() * gas.params().gravity[u(d)];
  }
  return r;
}

double TwoWayCoupling::mapped_solid_volume() const noexcept {
  double s = 0.0;
  for (double v : phi_c_) s += v;
  return s * grid_.cell_volume();
}

}  // namespace cgcm::gas
