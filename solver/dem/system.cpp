#include "solver/dem/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "solver/dem/diverged.hpp"
#include "solver/dem/effects_law.hpp"
#include "solver/dem/force_kernel.hpp"
#include "solver/dem/pair_law.hpp"
#include "solver/dem/verlet.hpp"

namespace cgcm::dem {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}  // namespace

template <class Law, bool Rotation, bool Record, bool Uniform>
void System::kernel(System& s, std::vector<PairForce>* rec) {
  const Law law = make_law<Law>(s.config_);  // effects_law.hpp: the parameters each part takes
  accumulate_pair_forces<Law, Rotation, Record, Uniform>(s.p_, s.nl_, s.history_, s.materials_, law, s.history_dt_,
                                                         rec, s.uniform_);
}

// The kernel of the effect set: the law from visit_law (the one map from effects to law
// types), times rotation on/off, times uniform particles or not.
template <bool Record>
System::Kernel System::select_kernel(const Effects& e, bool uniform) {
  return visit_law(e, [&]<class Law>() -> Kernel {
    if constexpr (!Record)  // the recording kernel is scalar, which gathers in any case
      if (uniform) return e.rotation ? &System::kernel<Law, true, false, true> : &System::kernel<Law, false, false, true>;
    return e.rotation ? &System::kernel<Law, true, Record, false> : &System::kernel<Law, false, Record, false>;
  });
}

bool System::find_uniform_particles() {
  const std::size_t n = p_.n_owned;
  constexpr int nq = 5;
  double lo[nq], hi[nq];
  std::fill(lo, lo + nq, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + nq, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const double q[nq] = {p_.radius[i], p_.inv_mass[i], static_cast<double>(p_.material[i]), p_.mass[i],
                          p_.inv_inertia[i]};
    for (int k = 0; k < nq; ++k) {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  }
  bool uniform = true;
  for (int k = 0; k < nq; ++k) {
    if (halo_) {
      lo[k] = halo_->min_over_ranks(lo[k]);
      hi[k] = halo_->max_over_ranks(hi[k]);
    }
    uniform = uniform && lo[k] == hi[k];
  }
  if (uniform) uniform_ = {lo[0], lo[1], static_cast<std::uint32_t>(lo[2]), lo[3], lo[4]};
  is_uniform_ = uniform;
  return uniform;
}

System::System(SystemConfig config, Particles particles, std::shared_ptr<Halo> halo)
    : System(Unbuilt{}, std::move(config), std::move(particles), std::move(halo)) {
  rebuild();
  refresh_forces();
  check_finite();
}

System::System(Unbuilt, SystemConfig config, Particles particles, std::shared_ptr<Halo> halo)
    : config_(std::move(config)), p_(std::move(particles)), halo_(std::move(halo)), materials_(config_.materials) {
  if (p_.n_owned == 0 && !halo_) throw std::invalid_argument("System: no particles");
  if (materials_.size() == 0) throw std::invalid_argument("System: no materials");
  p_.clear_ghosts();
  double r_min = p_.n_owned ? p_.radius[0] : std::numeric_limits<double>::infinity();
  double r_max = p_.n_owned ? p_.radius[0] : 0.0;
  for (std::size_t i = 0; i < p_.n_owned; ++i) {
    if (p_.material[i] >= materials_.size())
      throw std::invalid_argument("System: particle id " + std::to_string(p_.id[i]) + " has material index " +
                                  std::to_string(p_.material[i]) + " but only " +
                                  std::to_string(materials_.size()) + " materials are defined");
    r_min = std::min(r_min, p_.radius[i]);
    r_max = std::max(r_max, p_.radius[i]);
  }
  if (halo_) {  // every process takes the same time step and ghost range
    r_min = halo_->min_over_ranks(r_min);
    r_max = halo_->max_over_ranks(r_max);
    if (!(r_max > 0.0)) throw std::invalid_argument("System: no particles on any process");
  }
  {  // ids must be unique: the contact history is keyed by them (checked per process)
    std::vector<std::uint32_t> ids(p_.id.begin(), p_.id.begin() + static_cast<std::ptrdiff_t>(p_.n_owned));
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end())
      throw std::invalid_argument("System: particle ids are not unique");
  }
  if (config_.effects.cohesion == CohesionModel::plain) PlainVdw::validate(config_.plain_vdw);
  if (config_.effects.cohesion == CohesionModel::modified) ModifiedVdw::validate(config_.modified_vdw);

  limits_ = time_step_limit(materials_, r_min, config_.max_impact_speed, config_.safety);
  max_step_ = r_min;
  if (config_.dt > 0.0) {
    if (config_.dt > limits_.limit && !config_.allow_dt_above_limit)
      throw std::invalid_argument("System: dt = " + num(config_.dt) + " s exceeds the stability limit " +
                                  num(limits_.limit) + " s (min of t_c/10 = " + num(limits_.hertz_time / 10) +
                                  " s at " + num(config_.max_impact_speed) + " m/s and 0.2 t_R = " +
                                  num(0.2 * limits_.rayleigh_time) + " s); set allow_dt_above_limit to force it");
    dt_ = config_.dt;
  } else if (config_.dt == 0.0) {
    dt_ = limits_.recommended;
  } else {
    throw std::invalid_argument("System: dt = " + num(config_.dt) + " s is negative");
  }

  if (!std::isfinite(config_.box.shear_rate))
    throw std::invalid_argument("System: shear rate " + num(config_.box.shear_rate) + " 1/s is not finite");
  // The offset comes with the particles. A stress-controlled run's image speed is its state
  // (saved, or handed on by a restart on other processes): the rate follows from it.
  if (config_.box.shear_controlled && p_.shear.velocity != 0.0)
    config_.box.shear_rate = config_.box.rate_of_image_speed(p_.shear.velocity);
  else
    p_.shear.velocity = config_.box.shear_rate * config_.box.length.z;
  if (halo_) {  // every process slides its images alike (Lees-Edwards; MpiHalo refreshes them)
    const double offset = halo_->max_over_ranks(p_.shear.offset);
    if (halo_->min_over_ranks(p_.shear.offset) != offset)
      throw std::invalid_argument("System: the Lees-Edwards image offset differs between processes (at most " +
                                  num(offset) + " m)");
  }

  range_factor_ = range_factor(config_.effects);  // PairLaw::range_factor of the kernel's law (effects_law.hpp)
  skin_ = skin_for(config_, r_max);
  ghost_cut_ = ghost_range(config_, r_max);
  cell_ = ghost_cut_;
  if (halo_) halo_->check_range(ghost_cut_);
  const bool uniform = find_uniform_particles();
  kernel_ = select_kernel<false>(config_.effects, uniform);
  record_kernel_ = select_kernel<true>(config_.effects, uniform);
  if (!config_.effects.rotation)
    for (std::size_t i = 0; i < p_.n_owned; ++i) p_.omega[i] = {};
  history_dt_ = dt_;  // as refresh_forces leaves it
}

double System::ghost_range(const SystemConfig& c, double r_max) noexcept {
  return range_factor(c.effects) * 2.0 * r_max + skin_for(c, r_max);
}

SystemState System::save_state() const {
  SystemState st;
  st.particles = p_;
  st.nl_first = nl_.first();
  st.nl_partner = nl_.partner();
  st.history_values = history_.values;
  st.history_active = history_.active;
  st.time = time_;
  st.displacement_bound = displacement_bound_;
  st.steps = steps_;
  st.rebuilds = rebuilds_;
  st.dt = dt_;
  st.skin = skin_;
  return st;
}

System System::restore(SystemConfig config, SystemState state) {
  Particles owned = state.particles;
  owned.clear_ghosts();
  System s(std::move(config), std::move(owned));  // validation, kernels, dt, skin
  if (s.dt_ != state.dt || s.skin_ != state.skin)
    throw std::invalid_argument("System::restore: the saved state has dt = " + num(state.dt) + " s, skin = " +
                                num(state.skin) + " m; this configuration gives dt = " + num(s.dt_) + " s, skin = " +
                                num(s.skin_) + " m (not the run that saved it, or a build with another default step: " +
                                default_safety_before + ")");
  const std::size_t n_pairs = state.nl_partner.size();
  if (state.nl_first.size() != state.particles.n_owned + 1 ||
      (s.config_.effects.friction &&
       (state.history_values.size() != n_pairs || state.history_active.size() != n_pairs)))
    throw std::invalid_argument("System::restore: neighbour list or history does not match the saved particles");
  for (std::uint32_t j : state.nl_partner)
    if (j >= state.particles.size()) throw std::invalid_argument("System::restore: neighbour index out of range");
  if (state.particles.shear.velocity != s.p_.shear.velocity)
    throw std::invalid_argument("System::restore: the saved state slides its images at " +
                                num(state.particles.shear.velocity) + " m/s; this configuration at " +
                                num(s.p_.shear.velocity) + " m/s (another shear rate)");
  s.adopt(std::move(state));
  return s;
}

void System::adopt(SystemState&& state) {
  p_ = std::move(state.particles);
  nl_.assign(std::move(state.nl_first), std::move(state.nl_partner));
  history_.values = std::move(state.history_values);
  history_.active = std::move(state.history_active);
  time_ = state.time;
  steps_ = state.steps;
  rebuilds_ = state.rebuilds;
  displacement_bound_ = state.displacement_bound;
}

System System::restore(SystemConfig config, SystemState state, std::shared_ptr<Halo> halo) {
  if (!halo) return restore(std::move(config), std::move(state));
  // The state's own consistency first, agreed over the processes: a process alone in error
  // would leave the others waiting in the constructor's reductions.
  const Particles& sp = state.particles;
  const std::size_t n = sp.n_owned, entries = sp.size();
  std::string error;
  bool sizes = n <= entries && sp.external_force.size() == n && sp.ghost_owner.size() == entries - n &&
               sp.ghost_shift.size() == entries - n;
  state.particles.visit_entry_arrays([&](const auto& a) { sizes = sizes && a.size() == entries; });
  const std::size_t n_pairs = state.nl_partner.size();
  if (!sizes) error = "the saved particle arrays differ in length";
  else if (state.nl_first.size() != n + 1 || state.nl_first.front() != 0 || state.nl_first.back() != n_pairs ||
           !std::is_sorted(state.nl_first.begin(), state.nl_first.end()))
    error = "the saved neighbour list is not a list over the " + std::to_string(n) + " owned entries";
  else if (std::any_of(state.nl_partner.begin(), state.nl_partner.end(), [&](std::uint32_t j) { return j >= entries; }))
    error = "a saved neighbour index is out of range";
  else if (config.effects.friction ? (state.history_values.size() != n_pairs || state.history_active.size() != n_pairs)
                                   : (!state.history_values.empty() || !state.history_active.empty()))
    error = "the saved history does not match the neighbour list";
  else if (std::any_of(sp.material.begin(), sp.material.end(),
                       [&](std::uint32_t m) { return m >= config.materials.size(); }))
    error = "a saved particle has a material index past the " + std::to_string(config.materials.size()) + " materials";
  if (error.empty()) {  // the constructor's check of the owned ids, made here where every process learns of it
    std::vector<std::uint32_t> ids(sp.id.begin(), sp.id.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) error = "the saved owned particle ids are not unique";
  }
  if (halo->max_over_ranks(error.empty() ? 0.0 : 1.0) > 0.0)
    throw std::invalid_argument("System::restore: " + (error.empty() ? std::string("the state of another process does not fit") : error));
  Particles owned;
  owned.n_owned = n;
  const auto first_n = [n](const auto& a) { return std::decay_t<decltype(a)>(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n)); };
  owned.x = first_n(sp.x), owned.v = first_n(sp.v), owned.omega = first_n(sp.omega);
  owned.force = first_n(sp.force), owned.torque = first_n(sp.torque);
  owned.radius = first_n(sp.radius), owned.mass = first_n(sp.mass), owned.inv_mass = first_n(sp.inv_mass);
  owned.inv_inertia = first_n(sp.inv_inertia), owned.id = first_n(sp.id), owned.material = first_n(sp.material);
  owned.external_force = sp.external_force;
  owned.shear = sp.shear;
  System s(Unbuilt{}, std::move(config), std::move(owned), std::move(halo));  // validation, kernels, dt, skin
  std::string mismatch;
  if (s.dt_ != state.dt || s.skin_ != state.skin)
    mismatch = "the saved state has dt = " + num(state.dt) + " s, skin = " + num(state.skin) +
               " m; this configuration gives dt = " + num(s.dt_) + " s, skin = " + num(s.skin_) +
               " m (not the run that saved it, or a build with another default step: " + default_safety_before + ")";
  else if (state.particles.shear.velocity != s.p_.shear.velocity)
    mismatch = "the saved state slides its images at " + num(state.particles.shear.velocity) +
               " m/s; this configuration at " + num(s.p_.shear.velocity) + " m/s (another shear rate)";
  if (s.halo_->max_over_ranks(mismatch.empty() ? 0.0 : 1.0) > 0.0)
    throw std::invalid_argument("System::restore: " +
                                (mismatch.empty() ? std::string("another process's state is not this configuration's") : mismatch));
  s.adopt(std::move(state));
  return s;
}

void System::rebuild() {
  if (config_.effects.friction && rebuilds_ > 0) history_.stash(p_, nl_);
  if (p_.shear.active()) {  // delta grows between rebuilds (no jump of the images), is wrapped here,
    // before the particles crossing a sliding face are wrapped with it; every process alike
    const double lx = config_.box.length.x;
    p_.shear.offset -= lx * std::floor(p_.shear.offset / lx);
  }
  if (halo_) {
    halo_->migrate(p_, history_.stashed());  // wraps, moves particles and histories, drops ghosts
  } else {
    p_.clear_ghosts();
    config_.box.wrap_owned(p_);
  }
  const Subdomain sub = halo_ ? halo_->subdomain() : Subdomain{Vec3{}, config_.box.length};
  const CellGrid grid = neighbour_grid(sub.lo, sub.hi, ghost_cut_, cell_);
  p_.permute_owned(cell_sort_order(p_, grid));
  if (halo_) halo_->make_ghosts(p_, ghost_cut_);
  else config_.box.make_ghosts(p_, ghost_cut_);
  nl_.build(p_, grid, range_factor_, skin_);
  if (config_.effects.friction) history_.restore(p_, nl_);
  displacement_bound_ = 0.0;
  ++rebuilds_;
}

void System::compute_forces(std::vector<PairForce>* rec) {
  const std::size_t n = p_.n_owned;
  const Vec3 g = config_.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    p_.force[i] = p_.external_force[i] + p_.mass[i] * g;
    p_.torque[i] = {};
  }
  pair_forces(rec);
}

void System::pair_forces(std::vector<PairForce>* rec) {
  if (rec) {
    rec->clear();
    record_kernel_(*this, rec);
  } else {
    kernel_(*this, nullptr);
  }
  if (halo_) halo_->fold(p_);
  else p_.fold_ghost_forces();
}

void System::seed_history(std::span<const std::uint32_t> id_a, std::span<const std::uint32_t> id_b,
                          std::span<const Vec3> displacement) {
  if (id_a.size() != id_b.size() || id_a.size() != displacement.size())
    throw std::invalid_argument("System::seed_history: id and displacement arrays of different lengths");
  if (!config_.effects.friction) return;
  history_.seed(p_, nl_, id_a, id_b, displacement);
  refresh_forces();
  // The force evaluation re-caps sliding contacts with this step's velocities (the other
  // run capped them with its half-step ones); keep the histories exactly as given.
  history_.seed(p_, nl_, id_a, id_b, displacement);
}

void System::refresh_ghosts() {
  if (halo_) halo_->refresh(p_);
  else p_.refresh_ghosts();
}

void System::refresh_forces() {
  // forces at the current state without advancing the tangential displacements
  refresh_ghosts();
  history_dt_ = 0.0;
  compute_forces(nullptr);
  history_dt_ = dt_;
}

void System::set_shear_velocity(double u) {
  if (!config_.box.shear_controlled || !p_.shear.active())
    throw std::logic_error("System::set_shear_velocity: the box is not a stress-controlled sheared one");
  if (!std::isfinite(u)) throw std::invalid_argument("System::set_shear_velocity: image speed " + num(u) + " m/s");
  p_.shear.velocity = u;
  config_.box.shear_rate = config_.box.rate_of_image_speed(u);
}

void System::set_external_forces(std::span<const Vec3> f) {
  if (f.size() != p_.n_owned)
    throw std::invalid_argument("System::set_external_forces: one force per owned particle expected");
  for (std::size_t i = 0; i < p_.n_owned; ++i) {
    p_.force[i] += f[i] - p_.external_force[i];
    p_.external_force[i] = f[i];
  }
}

void System::step_and_record(std::vector<PairForce>& pairs) { advance(&pairs); }

void System::step() { advance(nullptr); }

void System::advance(std::vector<PairForce>* rec) {
  const double local_max_v2 = first_half();
  forces_of_step(local_max_v2, rec);
  end_step(second_half(), local_max_v2);
}

void System::run(std::size_t n_steps) {
  // Equal particles in a plain periodic box: the second half kick of each step and the first
  // half of the next in one pass over the arrays (verlet::kick_kick_drift), bit for bit
  // n_steps x step(); each step's checks follow that pass (a diverged step's error then
  // names the state half a step on, which no checkpoint ever holds).
  if (!is_uniform_ || config_.box.shear_rate != 0.0) {
    for (std::size_t s = 0; s < n_steps; ++s) step();
    return;
  }
  if (n_steps == 0) return;
  double local_max_v2 = first_half();
  for (std::size_t s = 0; s + 1 < n_steps; ++s) {
    forces_of_step(local_max_v2, nullptr);
    const std::size_t n = p_.n_owned;
    const double h = 0.5 * dt_;
    const verlet::KickKick kk = verlet::kick_kick_drift(p_.v.data(), p_.x.data(), p_.force.data(), p_.external_force.data(),
                                                        n, h * uniform_.inv_mass, dt_, uniform_.mass * config_.gravity);
    double sum = kk.sum;
    if (config_.effects.rotation)
      sum += verlet::kick_kick_reset(p_.omega.data(), p_.torque.data(), n, h * uniform_.inv_inertia);
    end_step(sum, local_max_v2);
    local_max_v2 = kk.max_v2;
  }
  forces_of_step(local_max_v2, nullptr);
  end_step(second_half(), local_max_v2);
}

// The first half kick, the drift, and the new force sum started at the external and body
// forces; the spins' first half kick. Returns this process's largest |v|^2 (under shear,
// of the peculiar velocity).
double System::first_half() {
  const std::size_t n = p_.n_owned;
  const double h = 0.5 * dt_;
  double max_v2 = 0.0;
  Vec3* x = p_.x.data();
  Vec3* v = p_.v.data();
  const Vec3* f = p_.force.data();
  const double* inv_m = p_.inv_mass.data();
  Vec3* fw = p_.force.data();
  const Vec3* ext = p_.external_force.data();
  const double* mass = p_.mass.data();
  const Vec3 g = config_.gravity;
  const double rate = config_.box.shear_rate;
  if (rate == 0.0 && is_uniform_) {  // the same loop element-wise (verlet.hpp)
    max_v2 = verlet::kick_drift(v, x, fw, ext, n, h * uniform_.inv_mass, dt_, uniform_.mass * g);
  } else if (rate == 0.0) {
    for (std::size_t i = 0; i < n; ++i) {  // half kick + drift; then start the new force sum
      v[i] += (h * inv_m[i]) * f[i];
      x[i] += dt_ * v[i];
      max_v2 = std::max(max_v2, norm2(v[i]));
      fw[i] = ext[i] + mass[i] * g;
    }
  } else {  // the same, with the speed relative to the streaming profile (rebuild bound below)
    const double z0 = 0.5 * config_.box.length.z;
    for (std::size_t i = 0; i < n; ++i) {
      v[i] += (h * inv_m[i]) * f[i];
      x[i] += dt_ * v[i];
      max_v2 = std::max(max_v2, norm2(v[i] - Vec3{rate * (x[i].z - z0), 0.0, 0.0}));
      fw[i] = ext[i] + mass[i] * g;
    }
    p_.shear.offset += dt_ * p_.shear.velocity;
  }
  if (config_.effects.rotation && is_uniform_)
    verlet::kick_reset(p_.omega.data(), p_.torque.data(), n, h * uniform_.inv_inertia);
  else if (config_.effects.rotation)
    for (std::size_t i = 0; i < n; ++i) {
      p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
      p_.torque[i] = {};
    }
  return max_v2;
}

// The rebuild test, the rebuild or the ghost refresh, and the pair forces of the step.
void System::forces_of_step(double local_max_v2, std::vector<PairForce>* rec) {
  // Rebuild once some particle may have moved more than skin/2 since the last build: the
  // sum over steps of dt max|v| bounds every particle's displacement.
  // Under shear max|v| is the largest peculiar speed |c| and two particles closer than
  // ghost_cut in z drift apart in x by at most |gamma_dot| (ghost_cut + 2 B_c) per unit
  // time (B_c: sum of dt max|c|), half of it counted per particle; see README (Lees-Edwards).
  // With a halo every process rebuilds together: the bound takes the largest speed of all.
  const double rate = config_.box.shear_rate;
  const double max_v2 = halo_ ? halo_->max_over_ranks(local_max_v2) : local_max_v2;
  displacement_bound_ += rate == 0.0 ? dt_ * std::sqrt(max_v2)
                                     : dt_ * (std::sqrt(max_v2) + std::abs(rate) * (0.5 * ghost_cut_ + displacement_bound_));
  if (displacement_bound_ > 0.5 * skin_) rebuild();
  else refresh_ghosts();
  pair_forces(rec);
}

// The second half kick (spins too). Returns a sum of the updated values that is finite iff
// they all are (a rebuild may have migrated particles: the count and arrays are re-read).
double System::second_half() {
  const std::size_t n_after = p_.n_owned;
  const double h = 0.5 * dt_;
  Vec3* x = p_.x.data();
  Vec3* v = p_.v.data();
  const Vec3* f = p_.force.data();
  const double* inv_m = p_.inv_mass.data();
  double sum = 0.0;
  if (is_uniform_) {
    sum = verlet::kick_sum(v, f, x, n_after, h * uniform_.inv_mass);
    if (config_.effects.rotation)
      sum += verlet::kick_sum(p_.omega.data(), p_.torque.data(), nullptr, n_after, h * uniform_.inv_inertia);
  } else {
    for (std::size_t i = 0; i < n_after; ++i) {
      v[i] += (h * inv_m[i]) * f[i];
      sum += (v[i].x + v[i].y + v[i].z) + (x[i].x + x[i].y + x[i].z);
    }
  }
  if (config_.effects.rotation && !is_uniform_)
    for (std::size_t i = 0; i < n_after; ++i) {
      p_.omega[i] += (h * p_.inv_inertia[i]) * p_.torque[i];
      sum += p_.omega[i].x + p_.omega[i].y + p_.omega[i].z;
    }
  return sum;
}

// The step's clock and its checks: `sum` finite iff the state is, local_max_v2 the largest
// |v|^2 of its drift.
void System::end_step(double sum, double local_max_v2) {
  time_ += dt_;
  ++steps_;
  if (!config_.check_finite) return;
  // A particle crossing more than its radius in one step has skipped its contacts: the
  // state explodes (an unresolved dt or a heavy overlap), well before it turns non-finite.
  const bool exploding = dt_ * dt_ * local_max_v2 > max_step_ * max_step_;
  if (halo_) {
    diverged_together(!std::isfinite(sum), exploding);
    return;
  }
  if (!std::isfinite(sum)) check_finite();
  if (exploding) report_exploding();
}

void System::diverged_together(bool nonfinite, bool exploding) const {
  // One reduction per step: a process that stopped alone would leave the others waiting in
  // the next halo exchange.
  if (halo_->max_over_ranks(nonfinite || exploding ? 1.0 : 0.0) == 0.0) return;
  if (nonfinite) check_finite();
  if (exploding) report_exploding();
  throw DivergedElsewhereError("DEM: the state diverged on another process at t = " + num(time_) + " s (step " +
                               std::to_string(steps_) + ")");
}

void System::report_exploding() const {
  // speeds relative to the streaming profile (the lab speed without shear)
  const auto c2 = [&](std::size_t i) { return norm2(p_.v[i] - config_.box.streaming_velocity(p_.x[i].z)); };
  std::size_t worst = 0;
  for (std::size_t i = 1; i < p_.n_owned; ++i)
    if (c2(i) > c2(worst)) worst = i;
  const double speed = std::sqrt(c2(worst));
  throw DivergedError("DEM: particle id " + std::to_string(p_.id[worst]) + " (entry " + std::to_string(worst) +
                      ") exploded: speed " + num(speed) + " m/s moves it " + num(speed * dt_ / p_.radius[worst]) +
                      " radii in one step of dt = " + num(dt_) + " s at t = " + num(time_) + " s (step " +
                      std::to_string(steps_) + "); lower dt or relax the initial overlaps");
}

void System::check_finite() const {
  for (std::size_t i = 0; i < p_.n_owned; ++i)
    if (!is_finite(p_.x[i]) || !is_finite(p_.v[i]) || !is_finite(p_.omega[i]) || !is_finite(p_.force[i]))
      throw DivergedError("DEM: particle id " + std::to_string(p_.id[i]) + " (entry " + std::to_string(i) +
                          ") has a non-finite position, velocity, angular velocity or force at t = " +
                               num(time_) + " s (step " + std::to_string(steps_) + ")");
}

double System::max_overlap_fraction() const {
  double worst = 0.0;
  const auto& first = nl_.first();
  const auto& partner = nl_.partner();
  for (std::size_t i = 0; i < p_.n_owned; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const double sum = p_.radius[i] + p_.radius[j];
      worst = std::max(worst, (sum - norm(p_.x[i] - p_.x[j])) / sum);
    }
  return halo_ ? halo_->max_over_ranks(worst) : worst;
}

std::size_t System::relax_overlaps(double v_cap, std::size_t max_steps, double overlap_tolerance) {
  if (!(v_cap > 0.0)) throw std::invalid_argument("relax_overlaps: v_cap must be > 0");
  std::size_t s = 0;
  const auto clip = [&] {
    for (std::size_t i = 0; i < p_.n_owned; ++i) {
      const double sp = norm(p_.v[i]);
      if (sp > v_cap) p_.v[i] *= v_cap / sp;
      const double spin = norm(p_.omega[i]) * p_.radius[i];
      if (spin > v_cap) p_.omega[i] *= v_cap / spin;
    }
  };
  clip();
  while (s < max_steps && max_overlap_fraction() > overlap_tolerance) {
    step();
    clip();
    ++s;
  }
  for (std::size_t i = 0; i < p_.n_owned; ++i) p_.v[i] = p_.omega[i] = {};
  refresh_forces();
  return s;
}

}  // namespace cgcm::dem
