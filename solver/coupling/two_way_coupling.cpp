#include "solver/coupling/two_way_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cgcm::coupling {

namespace {
constexpr std::size_t u(int d) { return static_cast<std::size_t>(d); }

// The sweeps' per-location operations with the location L a compile-time constant, so that
// ParticleStencil::w's lattice choice folds away (f: the padded lattice of location L).
template <int N, int L>
void scatter_at(double* f, const ParticleStencil& s, std::size_t sy, std::size_t sz, double q) {
  scatter1<N>(f + s.base[L], sy, sz, s.w(L, 0), s.w(L, 1), s.w(L, 2), q);
}
template <int N, int L>
double gather_at(const double* f, const ParticleStencil& s, std::size_t sy, std::size_t sz) {
  return gather1<N>(f + s.base[L], sy, sz, s.w(L, 0), s.w(L, 1), s.w(L, 2));
}
template <int N, int L>
void scatter_pair_at(double* f, const ParticleStencil& s, std::size_t sy, std::size_t sz, double qa, double qb) {
  scatter_pair<N>(f + 2 * std::size_t{s.base[L]}, sy, sz, s.w(L, 0), s.w(L, 1), s.w(L, 2), qa, qb);
}
template <int N, int L>
std::array<double, 2> gather_pair_at(const double* f, const ParticleStencil& s, std::size_t sy, std::size_t sz) {
  return gather_pair<N>(f + 2 * std::size_t{s.base[L]}, sy, sz, s.w(L, 0), s.w(L, 1), s.w(L, 2));
}
}  // namespace

TwoWayCoupling::TwoWayCoupling(const Grid& grid, CouplingParams params, std::shared_ptr<const gas::Distribution> dist)
    : grid_(grid),
      params_(params),
      dist_(std::move(dist)),
      layout_(dist_ ? dist_->layout(grid_) : gas::CellLayout(grid_)),
      halo_(dist_ ? dist_->lattice_halo(kBlockLayers) : nullptr),
      pad_(dist_ ? PaddedLayout(layout_, halo_.get()) : PaddedLayout(grid_)) {
  const std::size_t n = layout_.size();
  fields_.eps_cell.assign(n, 1.0);
  fields_.eps_face = make_face_field(layout_, 1.0);
  fields_.drag_coefficient = make_face_field(layout_);
  fields_.drag_source = make_face_field(layout_);
  phi_c_.assign(n, 0.0);
  phi_f_ = make_face_field(layout_);
}

void TwoWayCoupling::require_whole_grid(const char* what) const {
  if (dist_) throw std::logic_error(std::string("TwoWayCoupling::") + what + ": not available on a block of a decomposed grid");
}

// Three sweeps over the particles per coupling step, all with the weights the first one
// evaluates (particle_stencil, once per particle per gas step): map_solid (phi, and u^n at the
// particle, which needs no phi), map_drag (eps at the particle, the drag law once per particle,
// K and S) and particle_forces (u^{n+1} and grad p_g at the particle). phi must be complete
// before eps can be read back, hence two mapping sweeps. All three work on padded lattices
// (kernel.hpp).
void TwoWayCoupling::map(const ParticleView& p, const GasSolver& gas) {
  const Grid& g = grid_;
  if (gas.grid().dims() != g.dims() || gas.grid().h() != g.h() || gas.layout().size() != layout_.size() ||
      gas.layout().first_cell() != layout_.first_cell())
    throw std::invalid_argument("TwoWayCoupling::map: grid mismatch");
  const std::size_t np = p.size();
  if (p.v.size() != np || p.radius.size() != np || p.mass.size() != np)
    throw std::invalid_argument("TwoWayCoupling::map: particle arrays of different lengths");
  v_.assign(p.v.begin(), p.v.end());
  vol_.resize(np);
  gamma_.resize(np);
  eps_p_.resize(np);
  u_old_.resize(np);
  st_.resize(np);
  if (params_.kernel == MappingKernel::tsc) {
    map_solid<3>(p, gas);
    map_drag<3>(p, gas);
  } else {
    map_solid<2>(p, gas);
    map_drag<2>(p, gas);
  }
}

// phi on the cell centres and on each face family (eq. 2.13's 1 - eps), V_p, rho_bar (§2.2),
// u^n at each particle, and every particle's kernel weights for the two later sweeps.
template <int N>
CGCM_SIMD_CLONES void TwoWayCoupling::map_solid(const ParticleView& p, const GasSolver& gas) {
  const Grid& g = grid_;
  const std::size_t np = p.size(), sy = pad_.sy(), sz = pad_.sz();
  const double inv_vc = 1.0 / g.cell_volume();
  const auto& ug = gas.velocity();
  for (int d = 0; d < 3; ++d) pad_.fill<1>({ug[u(d)].data()}, pad_u_[u(d)]);  // u^n on faces d
  for (auto& f : pad_one_) f.assign(pad_.size() + kPaddedTail, 0.0);
  std::size_t outside = np;  // the first particle out of the block's reach
  const std::array<double*, 4> f{pad_one_[0].data(), pad_one_[1].data(), pad_one_[2].data(), pad_one_[3].data()};
  const std::array<const double*, 3> un{pad_u_[0].data(), pad_u_[1].data(), pad_u_[2].data()};
  const StencilFrame frame(g, pad_);
  double vsum = 0.0, msum = 0.0;
  for (std::size_t i = 0; i < np; ++i) {
    const double r = p.radius[i];
    vol_[i] = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    vsum += vol_[i];
    msum += p.mass[i];
    const double q = vol_[i] * inv_vc;
    ParticleStencil& s = st_[i];
    if (!(frame.block ? particle_stencil<N, true>(s, frame, p.x[i]) : particle_stencil<N, false>(s, frame, p.x[i]))) {
      outside = std::min(outside, i);
      continue;
    }
    scatter_at<N, kFaceX>(f[kFaceX], s, sy, sz, q);
    scatter_at<N, kFaceY>(f[kFaceY], s, sy, sz, q);
    scatter_at<N, kFaceZ>(f[kFaceZ], s, sy, sz, q);
    scatter_at<N, kCellCentre>(f[kCellCentre], s, sy, sz, q);
    u_old_[i] = Vec3{gather_at<N, kFaceX>(un[kFaceX], s, sy, sz), gather_at<N, kFaceY>(un[kFaceY], s, sy, sz),
                     gather_at<N, kFaceZ>(un[kFaceZ], s, sy, sz)};
  }
  if (dist_ && dist_->max(outside < np ? 1.0 : 0.0) > 0.0) {  // collective: every process throws
    std::string where = "another process";
    if (outside < np)
      where = "x = (" + std::to_string(p.x[outside][0]) + ", " + std::to_string(p.x[outside][1]) + ", " +
              std::to_string(p.x[outside][2]) + ") m";
    throw std::runtime_error("TwoWayCoupling::map: a particle at " + where +
                             " lies farther outside its process's block than the mapping's ghost layers reach "
                             "(the DEM migrates particles at its rebuilds; a rebuild is overdue)");
  }
  pad_.fold<1>(pad_one_[kCellCentre], {phi_c_.data()});
  for (int d = 0; d < 3; ++d) pad_.fold<1>(pad_one_[u(d)], {phi_f_[u(d)].data()});
  if (dist_) {
    vsum = dist_->sum(vsum);
    msum = dist_->sum(msum);
  }
  particle_volume_ = vsum;
  layout_.for_owned([&](std::size_t c) { fields_.eps_cell[c] = 1.0 - phi_c_[c]; });
  for (int d = 0; d < 3; ++d) layout_.for_owned([&](std::size_t c) { fields_.eps_face[u(d)][c] = 1.0 - phi_f_[u(d)][c]; });
  const double rho_g = gas.params().gas.rho;
  fields_.mixture_density = rho_g * (1.0 - vsum / g.volume()) + msum / g.volume();
}

// eps at each particle, gamma_i = DragLaw::coefficient (once per particle per gas
// step), and K = sum W gamma / V_c, S = sum W gamma (v - u^n(x_i)) / V_c + K u^n (coupling.hpp).
// Three loops: the drag law runs in one of its own, where its two pow calls follow each other
// without the vector state of the gathers and scatters around them (measured: the mapping
// 12 % faster than with the law between the gather and the scatters of each particle).
template <int N>
CGCM_SIMD_CLONES void TwoWayCoupling::map_drag(const ParticleView& p, const GasSolver& gas) {
  const Grid& g = grid_;
  const std::size_t np = p.size(), sy = pad_.sy(), sz = pad_.sz();
  const double inv_vc = 1.0 / g.cell_volume();
  const auto& ug = gas.velocity();
  const double rho_g = gas.params().gas.rho, mu_g = gas.params().gas.mu;
  pad_.fill<1>({phi_c_.data()}, pad_one_[kCellCentre]);
  for (auto& f : pad_pair_) f.assign(2 * pad_.size() + kPaddedTail, 0.0);  // (K, S) interleaved per node
  const double* phi = pad_one_[kCellCentre].data();
  for (std::size_t i = 0; i < np; ++i) eps_p_[i] = 1.0 - gather_at<N, kCellCentre>(phi, st_[i], sy, sz);
  for (std::size_t i = 0; i < np; ++i) {
    const Vec3 uo = u_old_[i];
    double slip2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double w = uo[u(d)] - v_[i][u(d)];
      slip2 += w * w;
    }
    physics::DragState ds;
    ds.d = 2.0 * p.radius[i];
    ds.eps = eps_p_[i];
    ds.slip = std::sqrt(slip2);
    ds.rho_g = rho_g;
    ds.mu_g = mu_g;
    gamma_[i] = params_.drag.coefficient(ds);  // clamps eps to the law's floor itself
  }
  for (std::size_t i = 0; i < np; ++i) {
    const ParticleStencil& s = st_[i];
    const Vec3 uo = u_old_[i];
    const double gam = gamma_[i], k = gam * inv_vc;
    scatter_pair_at<N, kFaceX>(pad_pair_[kFaceX].data(), s, sy, sz, k, gam * (v_[i][0] - uo[0]) * inv_vc);
    scatter_pair_at<N, kFaceY>(pad_pair_[kFaceY].data(), s, sy, sz, k, gam * (v_[i][1] - uo[1]) * inv_vc);
    scatter_pair_at<N, kFaceZ>(pad_pair_[kFaceZ].data(), s, sy, sz, k, gam * (v_[i][2] - uo[2]) * inv_vc);
  }
  auto& K = fields_.drag_coefficient;
  auto& S = fields_.drag_source;
  for (int d = 0; d < 3; ++d) {
    pad_.fold<2>(pad_pair_[u(d)], {K[u(d)].data(), S[u(d)].data()});
    layout_.for_owned([&](std::size_t c) { S[u(d)][c] += K[u(d)][c] * ug[u(d)][c]; });
  }
}

void TwoWayCoupling::initialize(const ParticleView& p, GasSolver& gas) {
  map(p, gas);
  gas.set_void_fraction(fields_.eps_cell, fields_.eps_face);
}

void TwoWayCoupling::particle_forces(const GasSolver& gas, std::span<Vec3> force) const {
  if (force.size() != st_.size()) throw std::invalid_argument("TwoWayCoupling::particle_forces: force span has the wrong length");
  const auto& ug = gas.velocity();
  std::vector<double> gp(layout_.size());
  for (int d = 0; d < 3; ++d) {  // (grad p_g'', u_g) interleaved per padded node
    layout_.for_owned([&](std::size_t c) { gp[c] = gas.pressure_gradient(d, c); });
    pad_.fill<2>({gp.data(), ug[u(d)].data()}, pad_pair_[u(d)]);
  }
  if (params_.kernel == MappingKernel::tsc) forces<3>(gas, force);
  else forces<2>(gas, force);
}

// f_{g->p,i} = -V_p grad p_g(x_i) + gamma_i (u_g^{n+1}(x_i) - v_i), grad p_g = grad p_g'' + rho_bar g (§2.2).
template <int N>
CGCM_SIMD_CLONES void TwoWayCoupling::forces(const GasSolver& gas, std::span<Vec3> force) const {
  const Vec3& gv = gas.params().gravity;
  const double rho_bar = gas.mixture_density();
  const std::size_t sy = pad_.sy(), sz = pad_.sz();
  for (std::size_t i = 0; i < st_.size(); ++i) {
    const ParticleStencil& s = st_[i];
    const std::array<std::array<double, 2>, 3> at{gather_pair_at<N, kFaceX>(pad_pair_[kFaceX].data(), s, sy, sz),
                                                  gather_pair_at<N, kFaceY>(pad_pair_[kFaceY].data(), s, sy, sz),
                                                  gather_pair_at<N, kFaceZ>(pad_pair_[kFaceZ].data(), s, sy, sz)};
    Vec3 f{};
    for (std::size_t d = 0; d < 3; ++d) {
      const auto [gp, ugi] = at[d];  // (grad p_g'', u_g) at x_i
      f[d] = -vol_[i] * (gp + rho_bar * gv[d]) + gamma_[i] * (ugi - v_[i][d]);
    }
    force[i] = f;
  }
}

GasStepStats TwoWayCoupling::step(const ParticleView& p, GasSolver& gas, double dt, std::span<Vec3> force) {
  map(p, gas);
  const GasStepStats st = gas.step(dt, &fields_);
  particle_forces(gas, force);
  return st;
}

Vec3 TwoWayCoupling::gas_velocity_at(const GasSolver& gas, const Vec3& x) const {
  require_whole_grid("gas_velocity_at");
  Vec3 r{};
  for (int d = 0; d < 3; ++d) r[u(d)] = stencil(grid_, d, x, params_.kernel).gather(gas.velocity()[u(d)]);
  return r;
}

double TwoWayCoupling::void_fraction_at(const Vec3& x) const {
  require_whole_grid("void_fraction_at");
  return 1.0 - stencil(grid_, kCellCentre, x, params_.kernel).gather(phi_c_);
}

Vec3 TwoWayCoupling::pressure_gradient_at(const GasSolver& gas, const Vec3& x) const {
  require_whole_grid("pressure_gradient_at");
  Vec3 r{};
  for (int d = 0; d < 3; ++d) {
    const Stencil3D s = stencil(grid_, d, x, params_.kernel);
    double acc = 0.0;
    s.for_each([&](std::size_t c, double w) { acc += w * gas.pressure_gradient(d, c); });
    r[u(d)] = acc + gas.mixture_density() * gas.params().gravity[u(d)];
  }
  return r;
}

double TwoWayCoupling::mapped_solid_volume() const {
  double s = 0.0;
  layout_.for_owned([&](std::size_t c) { s += phi_c_[c]; });
  return (dist_ ? dist_->sum(s) : s) * grid_.cell_volume();
}

}  // namespace cgcm::coupling
