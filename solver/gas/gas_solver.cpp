#include "solver/gas/gas_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cgcm::gas {

namespace {
constexpr std::size_t u(int d) { return static_cast<std::size_t>(d); }
}  // namespace

GasSolver::GasSolver(const Grid& grid, GasParams params, std::shared_ptr<const Distribution> dist)
    : grid_(grid),
      layout_(dist ? dist->layout(grid_) : CellLayout(grid_)),
      dist_(std::move(dist)),
      halo_(dist_ ? dist_->lattice_halo(1) : nullptr),
      params_(params),
      solver_(dist_ ? dist_->pressure_solver(grid_, layout_, params.pressure)
                    : std::make_unique<PressureSolver>(grid_, params.pressure)),
      u_(make_face_field(layout_)),
      eps_f_(make_face_field(layout_, 1.0)),
      h_prev_(make_face_field(layout_)),
      coeff_(make_face_field(layout_)),
      uhat_(make_face_field(layout_)),
      a_(make_face_field(layout_)),
      p_(layout_.size(), 0.0),
      eps_c_(layout_.size(), 1.0),
      rhs_(layout_.size(), 0.0),
      deps_dt_(layout_.size(), 0.0),
      rho_bar_(params.gas.rho) {
  if (!(params_.gas.rho > 0.0) || !(params_.gas.mu >= 0.0)) throw std::invalid_argument("GasSolver: need rho_g > 0, mu_g >= 0");
  if (!(params_.eps_floor > 0.0 && params_.eps_floor <= 1.0)) throw std::invalid_argument("GasSolver: eps_floor must be in (0, 1]");
}

void GasSolver::fill(std::vector<double>& f) const {
  if (halo_) halo_->fill_ghosts(f, 1);
}
void GasSolver::fill(FaceField& f) const {
  for (auto& fd : f) fill(fd);
}

void GasSolver::refresh_ghosts() {
  fill(u_);
  fill(eps_f_);
  fill(eps_c_);
  fill(p_);
}

GasState GasSolver::save_state() const {
  if (!layout_.is_block()) return {u_, eps_f_, h_prev_, p_, eps_c_, rho_bar_, dt_prev_, time_, steps_};
  auto face = [this](const FaceField& f) { return FaceField{layout_.pack(f[0]), layout_.pack(f[1]), layout_.pack(f[2])}; };
  return {face(u_), face(eps_f_), face(h_prev_), layout_.pack(p_), layout_.pack(eps_c_), rho_bar_, dt_prev_, time_, steps_};
}

void GasSolver::restore(GasState st) {
  const std::size_t n = layout_.owned();
  bool ok = st.p.size() == n && st.eps_c.size() == n;
  for (int d = 0; d < 3; ++d)
    ok = ok && st.u[u(d)].size() == n && st.eps_f[u(d)].size() == n && st.h_prev[u(d)].size() == n;
  if (!ok) throw std::invalid_argument("GasSolver::restore: the saved gas state does not fit this grid");
  if (!layout_.is_block()) {
    u_ = std::move(st.u);
    eps_f_ = std::move(st.eps_f);
    h_prev_ = std::move(st.h_prev);
    p_ = std::move(st.p);
    eps_c_ = std::move(st.eps_c);
  } else {
    for (int d = 0; d < 3; ++d) {
      layout_.unpack(st.u[u(d)], u_[u(d)]);
      layout_.unpack(st.eps_f[u(d)], eps_f_[u(d)]);
      layout_.unpack(st.h_prev[u(d)], h_prev_[u(d)]);
    }
    layout_.unpack(st.p, p_);
    layout_.unpack(st.eps_c, eps_c_);
    refresh_ghosts();
  }
  rho_bar_ = st.rho_bar;
  dt_prev_ = st.dt_prev;
  time_ = st.time;
  steps_ = st.steps;
}

void GasSolver::set_void_fraction(const ScalarField& eps_cell, const FaceField& eps_face) {
  const std::size_t n = layout_.size();
  if (eps_cell.size() != n) throw std::invalid_argument("GasSolver::set_void_fraction: size mismatch");
  const double fl = params_.eps_floor;
  layout_.for_owned([&](std::size_t c) { eps_c_[c] = std::clamp(eps_cell[c], fl, 1.0); });
  for (int d = 0; d < 3; ++d) {
    if (eps_face[u(d)].size() != n) throw std::invalid_argument("GasSolver::set_void_fraction: size mismatch");
    layout_.for_owned([&](std::size_t c) { eps_f_[u(d)][c] = std::clamp(eps_face[u(d)][c], fl, 1.0); });
  }
  fill(eps_c_);
  fill(eps_f_);
}

// H = -div(rho eps u u) + div(tau_g), tau_g = eps mu (grad u + grad u^T - 2/3 div u I), eq. (2.14),
// on the faces, in flux form (each flux is added to one face and subtracted from its
// neighbour, so sum_faces H = 0 exactly: these terms move gas momentum, never create it).
// Each flux is computed once, by the owned cell it belongs to (normal fluxes: the cell
// centre; edge fluxes: the edge at the cell's lower d-e corner); on a block the ghosts of
// u and eps are current (step() keeps them so) and fluxes written into ghost faces are
// summed into their owners at the end.
void GasSolver::explicit_terms(FaceField& h) const {
  const CellLayout& g = layout_;
  const std::size_t n = g.size();
  const double ih = 1.0 / grid_.h();
  const double rho = params_.gas.rho, mu = params_.gas.mu;
  for (auto& hd : h) std::fill(hd.begin(), hd.end(), 0.0);

  // mass flux per unit rho on the faces, m_d = eps_d u_d (ghosts included)
  FaceField m = make_face_field(g);
  for (int d = 0; d < 3; ++d)
    for (std::size_t c = 0; c < n; ++c) m[u(d)][c] = eps_f_[u(d)][c] * u_[u(d)][c];

  std::vector<double> div;
  if (params_.viscous) {
    div.assign(n, 0.0);
    g.for_owned([&](std::size_t c) {
      for (int d = 0; d < 3; ++d) div[c] += (u_[u(d)][g.upper(c, d)] - u_[u(d)][c]) * ih;
    });
  }

  for (int d = 0; d < 3; ++d) {
    const auto& ud = u_[u(d)];
    const auto& md = m[u(d)];
    auto& hd = h[u(d)];
    // normal fluxes at the cell centres
    g.for_owned([&](std::size_t c) {
      const std::size_t up = g.upper(c, d);
      double f = 0.0;
      if (params_.convection) f -= rho * 0.25 * (md[c] + md[up]) * (ud[c] + ud[up]);
      if (params_.viscous) f += eps_c_[c] * mu * (2.0 * (ud[up] - ud[c]) * ih - (2.0 / 3.0) * div[c]);
      // f is the (momentum flux into +d) with sign folded: H_face = (F(c) - F(lower)) / h
      hd[up] -= f * ih;
      hd[c] += f * ih;
    });
    // tangential fluxes on the (d, e) edges at the lower d-e corner of each cell
    for (int e = 0; e < 3; ++e) {
      if (e == d) continue;
      const auto& me = m[u(e)];
      const auto& ue = u_[u(e)];
      g.for_owned([&](std::size_t c) {
        const std::size_t lo_d = g.lower(c, d), lo_e = g.lower(c, e);
        double f = 0.0;
        if (params_.convection) f -= rho * 0.25 * (me[c] + me[lo_d]) * (ud[c] + ud[lo_e]);
        if (params_.viscous && e > d) {
          // symmetric stress tau_de on the edge; added to both momentum components below
          const double eps_edge = 0.25 * (eps_c_[c] + eps_c_[lo_d] + eps_c_[lo_e] + eps_c_[g.lower(lo_d, e)]);
          const double tau = eps_edge * mu * ((ud[c] - ud[lo_e]) * ih + (ue[c] - ue[lo_d]) * ih);
          h[u(e)][c] -= tau * ih;
          h[u(e)][lo_d] += tau * ih;
          f += tau;
        }  // (tau_de for e < d was added to both components when the loop had (e, d))
        // d-momentum flux in the e direction on this edge: d-face c is above it in e.
        hd[c] -= f * ih;
        hd[lo_e] += f * ih;
      });
    }
  }
  if (halo_)
    for (auto& hd : h) halo_->sum_into_owners(hd, 1);
}

// Discrete div(eps v) at cell c on the MAC grid, eps = the face void fractions in use:
// sum_d (eps_d v_d at the upper d-face - at the lower d-face) / h, summed over d = x, y, z in
// that order (the one summation of eq. (2.13)'s flux term: predictor, residual and
// max_divergence give bit-identical sums for the same fields).
double GasSolver::div_eps(const FaceField& v, std::size_t c, double ih) const noexcept {
  double div = 0.0;
  for (int d = 0; d < 3; ++d) {
    const std::size_t up = layout_.upper(c, d);
    div += (eps_f_[u(d)][up] * v[u(d)][up] - eps_f_[u(d)][c] * v[u(d)][c]) * ih;
  }
  return div;
}

void GasSolver::check_coupling(const PhaseCoupling& cpl) const {
  const std::size_t n = layout_.size();
  if (cpl.eps_cell.size() != n) throw std::invalid_argument("GasSolver::step: coupling field size mismatch");
  for (int d = 0; d < 3; ++d)
    if (cpl.eps_face[u(d)].size() != n || cpl.drag_coefficient[u(d)].size() != n || cpl.drag_source[u(d)].size() != n)
      throw std::invalid_argument("GasSolver::step: coupling field size mismatch");
}

// momentum predictor with implicit drag: (rho eps'/dt + K) u' = rho eps u/dt + H + eps'(rho - rho_bar) g + S - eps' grad p''
// with H = c1 h + c0 h_prev (Adams-Bashforth 2); fills uhat_, a_ = eps'/(rho eps'/dt + K),
// coeff_ = eps' a_ and sets the face void fractions to eps' (ghosts of uhat_ and eps_f_ filled).
void GasSolver::predict_momentum(double dt, const PhaseCoupling* cpl, const FaceField& h, double c1, double c0,
                                 double rho_bar) {
  const double rho = params_.gas.rho;
  const double fl = params_.eps_floor;
  for (int d = 0; d < 3; ++d) {
    const double gd = params_.gravity[u(d)];
    layout_.for_owned([&](std::size_t c) {
      const double eps_old = eps_f_[u(d)][c];
      const double eps_new = cpl ? std::clamp(cpl->eps_face[u(d)][c], fl, 1.0) : eps_old;
      const double k = cpl ? cpl->drag_coefficient[u(d)][c] : 0.0;
      const double s = cpl ? cpl->drag_source[u(d)][c] : 0.0;
      const double hab = c1 * h[u(d)][c] + c0 * h_prev_[u(d)][c];
      const double denom = rho * eps_new / dt + k;
      // body force: gas weight rho eps g and the mean drive -eps rho_bar g (§2.2)
      uhat_[u(d)][c] = (rho * eps_old * u_[u(d)][c] / dt + hab + eps_new * (rho - rho_bar) * gd + s) / denom;
      a_[u(d)][c] = eps_new / denom;
      coeff_[u(d)][c] = eps_new * a_[u(d)][c];
      eps_f_[u(d)][c] = eps_new;
    });
  }
  fill(uhat_);
  fill(eps_f_);
}

// continuity source and divergence of the predicted mass flux, eq. (2.13):
// rhs_ = -(eps^{n+1} - eps^n)/dt - div(eps^{n+1} uhat); sets the cell void fractions to eps^{n+1}.
void GasSolver::continuity_source(double dt, const PhaseCoupling* cpl) {
  const double fl = params_.eps_floor;
  const double ih = 1.0 / grid_.h();
  layout_.for_owned([&](std::size_t c) {
    const double eps_new = cpl ? std::clamp(cpl->eps_cell[c], fl, 1.0) : eps_c_[c];
    const double div = div_eps(uhat_, c, ih);
    deps_dt_[c] = (eps_new - eps_c_[c]) / dt;
    rhs_[c] = -deps_dt_[c] - div;
    eps_c_[c] = eps_new;
  });
  fill(eps_c_);
}

// projection: u^{n+1} = uhat - A grad p'' (ghosts of u filled)
void GasSolver::correct_velocity() {
  const double ih = 1.0 / grid_.h();
  for (int d = 0; d < 3; ++d)
    layout_.for_owned([&](std::size_t c) {
      u_[u(d)][c] = uhat_[u(d)][c] - a_[u(d)][c] * (p_[c] - p_[layout_.lower(c, d)]) * ih;
    });
  fill(u_);
}

// achieved discrete continuity, eq. (2.13): max_c |div(eps u^{n+1}) + (eps^{n+1} - eps^n)/dt| dt
double GasSolver::continuity_residual(double dt) const {
  const double ih = 1.0 / grid_.h();
  double res = 0.0;
  layout_.for_owned([&](std::size_t c) { res = std::max(res, std::abs(div_eps(u_, c, ih) + deps_dt_[c])); });
  return global_max(res) * dt;
}

GasStepStats GasSolver::step(double dt, const PhaseCoupling* cpl) {
  if (!(dt > 0.0)) throw std::invalid_argument("GasSolver::step: dt must be > 0");
  // explicit terms at time n (old eps, old u)
  FaceField h = make_face_field(layout_);
  explicit_terms(h);
  const bool ab2 = dt_prev_ > 0.0;
  const double w = ab2 ? dt / dt_prev_ : 0.0;
  const double c1 = ab2 ? 1.0 + 0.5 * w : 1.0, c0 = ab2 ? -0.5 * w : 0.0;

  const double rho_bar = cpl ? cpl->mixture_density : params_.gas.rho;
  if (cpl) check_coupling(*cpl);
  predict_momentum(dt, cpl, h, c1, c0, rho_bar);
  continuity_source(dt, cpl);
  GasStepStats st;
  st.pressure = solver_->solve(coeff_, rhs_, p_);
  fill(p_);
  correct_velocity();

  h_prev_ = std::move(h);
  dt_prev_ = dt;
  rho_bar_ = rho_bar;
  time_ += dt;
  ++steps_;
  st.continuity_residual = continuity_residual(dt);
  return st;
}

Vec3 GasSolver::momentum() const {
  Vec3 p{};
  const double f = params_.gas.rho * grid_.cell_volume();
  for (int d = 0; d < 3; ++d) {
    double s = 0.0;
    layout_.for_owned([&](std::size_t c) { s += eps_f_[u(d)][c] * u_[u(d)][c]; });
    p[u(d)] = f * global_sum(s);
  }
  return p;
}

double GasSolver::kinetic_energy() const {
  double s = 0.0;
  for (int d = 0; d < 3; ++d)
    layout_.for_owned([&](std::size_t c) { s += eps_f_[u(d)][c] * u_[u(d)][c] * u_[u(d)][c]; });
  return 0.5 * params_.gas.rho * grid_.cell_volume() * global_sum(s);
}

double GasSolver::max_divergence() const {
  double m = 0.0;
  const double ih = 1.0 / grid_.h();
  layout_.for_owned([&](std::size_t c) { m = std::max(m, std::abs(div_eps(u_, c, ih))); });
  return global_max(m);
}

CflNumbers GasSolver::cfl(double dt) const {
  CflNumbers r;
  double umax = 0.0;
  for (const auto& ud : u_) layout_.for_owned([&](std::size_t c) { umax = std::max(umax, std::abs(ud[c])); });
  r.convective = global_max(umax) * dt / grid_.h();
  r.viscous = 6.0 * params_.gas.mu / params_.gas.rho * dt / (grid_.h() * grid_.h());
  return r;
}

}  // namespace cgcm::gas
