#pragma once
// Structure-of-arrays particle storage. Entries [0, n_owned) are the particles this
// process owns; entries [n_owned, size()) are ghost images (periodic images, or copies of
// another process's entries in an MPI halo, halo.hpp), refreshed from their owners every
// step. A ghost carries its owner's id, radius, mass and material; ghost_owner[g - n_owned]
// is the owner's index and ghost_shift[g - n_owned] the image offset (x_ghost = x_owner +
// shift); a halo copy has no local owner (kNoLocalOwner) and is refreshed by its Halo.
//
// Lees-Edwards (sliding periodic) boundary, flow along x, gradient along z: the periodic
// images above the box (shift.z = +L_z) slide by +offset in x and stream at +velocity =
// gamma_dot L_z in x, those below by -offset and -velocity (`shear`). A ghost whose shift
// has a z part is such an image: x_ghost = x_owner + shift +- offset e_x and
// v_ghost = v_owner +- velocity e_x. With shear inactive nothing of this runs.
#include <algorithm>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "solver/math/vec3.hpp"

namespace cgcm::dem {

struct ShearImages {
  double offset = 0.0;    // delta = accumulated gamma_dot L_z t (kept in [0, L_x) at rebuilds) [m]
  double velocity = 0.0;  // gamma_dot L_z [m/s]
  [[nodiscard]] bool active() const noexcept { return offset != 0.0 || velocity != 0.0; }
  // +1 for an image above the box, -1 below, 0 for one in the same z layer
  [[nodiscard]] static double layer(const Vec3& shift) noexcept {
    return shift.z > 0.0 ? 1.0 : (shift.z < 0.0 ? -1.0 : 0.0);
  }
};

struct Particles {
  // per entry (owned and ghost)
  std::vector<Vec3> x;            // position [m]
  std::vector<Vec3> v;            // velocity [m/s]
  std::vector<Vec3> omega;        // angular velocity [1/s]
  std::vector<Vec3> force;        // total force of the current step [N]
  std::vector<Vec3> torque;       // total torque [N m]
  std::vector<double> radius;     // [m]
  std::vector<double> mass;       // [kg]
  std::vector<double> inv_mass;   // 1/m
  std::vector<double> inv_inertia;  // 1/I, I = 2/5 m r^2 (solid sphere)
  std::vector<std::uint32_t> id;        // global id, unique among owned particles
  std::vector<std::uint32_t> material;  // index into the MaterialTable
  // per owned particle: external force added every step (the gas-coupling hook). Kept in
  // the same order as the owned entries (the order changes at neighbour-list rebuilds:
  // look particles up by `id` or by position, never by a cached index).
  std::vector<Vec3> external_force;
  // per ghost
  std::vector<std::uint32_t> ghost_owner;
  std::vector<Vec3> ghost_shift;

  std::size_t n_owned = 0;
  ShearImages shear;  // Lees-Edwards images (inactive: plain periodic)

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  [[nodiscard]] std::size_t n_ghost() const noexcept { return x.size() - n_owned; }

  // Append an owned particle (only valid while there are no ghosts). Returns its index.
  std::size_t add(const Vec3& pos, const Vec3& vel, double r, double density, std::uint32_t mat,
                  std::uint32_t global_id, const Vec3& ang_vel = {}) {
    if (n_ghost() != 0) throw std::logic_error("Particles::add: remove ghosts first");
    if (!(r > 0.0) || !(density > 0.0)) throw std::invalid_argument("Particles::add: radius and density must be > 0");
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    x.push_back(pos);
    v.push_back(vel);
    omega.push_back(ang_vel);
    force.push_back({});
    torque.push_back({});
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / (0.4 * m * r * r));
    id.push_back(global_id);
    material.push_back(mat);
    external_force.push_back({});
    ++n_owned;
    return n_owned - 1;
  }

  // The arrays with one element per entry (owned and ghost), and those with one per owned
  // particle (the per-entry ones and external_force): the one list of the fields, for
  // every operation that moves whole particles (reserve, permute, migrate, copy).
  template <class F>
  void visit_entry_arrays(F&& f) {
    f(x); f(v); f(omega); f(force); f(torque); f(radius); f(mass); f(inv_mass); f(inv_inertia); f(id); f(material);
  }
  template <class F>
  void visit_owned_arrays(F&& f) {
    visit_entry_arrays(f);
    f(external_force);
  }

  // Room for n entries (owned + ghosts) in the per-entry arrays, and not much more: an
  // array filled by push_back holds up to twice its size (at 37 k particles that was 3 MB
  // of the run's 18 MB peak heap), so room beyond n by more than a quarter is given back.
  void reserve(std::size_t n) {
    visit_entry_arrays([n](auto& a) { fit_capacity(a, n); });
    fit_capacity(external_force, n_owned);
    fit_capacity(ghost_owner, n - std::min(n, n_owned));
    fit_capacity(ghost_shift, n - std::min(n, n_owned));
  }

  // Room for n owned particles before they are added (no ghosts yet), allocated once.
  void reserve_owned(std::size_t n) {
    visit_owned_arrays([n](auto& a) { fit_capacity(a, n); });
  }

  // Drop all ghosts (back to the owned entries only).
  void clear_ghosts() { resize_entries(n_owned); ghost_owner.clear(); ghost_shift.clear(); }

  // Append a ghost image of entry `src` (owned or ghost) shifted by `shift`.
  void add_ghost(std::size_t src, const Vec3& shift) {
    const std::uint32_t owner = src < n_owned ? static_cast<std::uint32_t>(src) : ghost_owner[src - n_owned];
    const Vec3 total = src < n_owned ? shift : ghost_shift[src - n_owned] + shift;
    if (shear.active()) {
      const double s = ShearImages::layer(total);
      x.push_back(x[owner] + total + Vec3{s * shear.offset, 0.0, 0.0});
      v.push_back(v[owner] + Vec3{s * shear.velocity, 0.0, 0.0});
    } else {
      x.push_back(x[owner] + total);
      v.push_back(v[owner]);
    }
    omega.push_back(omega[owner]);
    force.push_back({});
    torque.push_back({});
    radius.push_back(radius[owner]);
    mass.push_back(mass[owner]);
    inv_mass.push_back(inv_mass[owner]);
    inv_inertia.push_back(inv_inertia[owner]);
    id.push_back(id[owner]);
    material.push_back(material[owner]);
    ghost_owner.push_back(owner);
    ghost_shift.push_back(total);
  }

  // Copy owner state into the ghosts (forward communication).
  void refresh_ghosts() noexcept {
    if (shear.active()) [[unlikely]] {
      refresh_sheared_ghosts();
      return;
    }
    const std::size_t ng = n_ghost();
    for (std::size_t g = 0; g < ng; ++g) {
      const std::uint32_t o = ghost_owner[g];
      x[n_owned + g] = x[o] + ghost_shift[g];
      v[n_owned + g] = v[o];
      omega[n_owned + g] = omega[o];
    }
  }

  // Add ghost forces and torques onto their owners and clear them (reverse communication).
  void fold_ghost_forces() noexcept {
    const std::size_t ng = n_ghost();
    for (std::size_t g = 0; g < ng; ++g) {
      const std::uint32_t o = ghost_owner[g];
      force[o] += force[n_owned + g];
      torque[o] += torque[n_owned + g];
      force[n_owned + g] = {};
      torque[n_owned + g] = {};
    }
  }

  // Reorder the owned particles: new entry k is old entry order[k]. No ghosts allowed.
  // In place (cycle by cycle), so that no copy of the arrays is made or kept: the only
  // scratch is one byte per owned particle, freed on return.
  void permute_owned(const std::vector<std::uint32_t>& order) {
    if (n_ghost() != 0) throw std::logic_error("Particles::permute_owned: remove ghosts first");
    if (order.size() != n_owned) throw std::invalid_argument("Particles::permute_owned: one index per owned particle");
    std::vector<std::uint8_t> done(order.size());
    visit_owned_arrays([&](auto& a) { permute(a, order, done); });
  }

  // Keep the owned entries with keep[i] != 0, in their order (a domain decomposition drops
  // the particles it has sent away). No ghosts allowed.
  void keep_owned(const std::vector<std::uint8_t>& keep) {
    if (n_ghost() != 0) throw std::logic_error("Particles::keep_owned: remove ghosts first");
    std::size_t n = 0;
    for (std::size_t i = 0; i < n_owned; ++i)
      if (keep[i]) {
        if (n != i) visit_owned_arrays([&](auto& a) { a[n] = a[i]; });
        ++n;
      }
    n_owned = n;
    visit_owned_arrays([n](auto& a) { a.resize(n); });
  }

  // Append `count` owned entries whose fields another process has sent; `read(a, k)` sets
  // a[k] for each of the arrays in visit_owned_arrays' order. No ghosts allowed.
  template <class Read>
  void append_owned(std::size_t count, Read&& read) {
    if (n_ghost() != 0) throw std::logic_error("Particles::append_owned: remove ghosts first");
    const std::size_t n0 = n_owned;
    visit_owned_arrays([&](auto& a) {
      a.resize(n0 + count);
      for (std::size_t k = 0; k < count; ++k) read(a, n0 + k);
    });
    n_owned = n0 + count;
  }

  // A ghost that copies an entry of another process (an MPI halo ghost) has no local owner.
  static constexpr std::uint32_t kNoLocalOwner = 0xffffffffu;

  // Append `count` ghosts whose per-entry fields another process has sent (force and torque
  // start at zero); `read(a, k)` sets a[k]. ghost_owner is `owner` (kNoLocalOwner for a
  // copy of another process's entry), ghost_shift zero: the halo refreshes them.
  template <class Read>
  void append_ghosts(std::size_t count, std::uint32_t owner, Read&& read) {
    const std::size_t n0 = size();
    visit_entry_arrays([&](auto& a) {
      a.resize(n0 + count);
      for (std::size_t k = 0; k < count; ++k) read(a, n0 + k);
    });
    for (std::size_t k = 0; k < count; ++k) force[n0 + k] = torque[n0 + k] = {};
    ghost_owner.resize(ghost_owner.size() + count, owner);
    ghost_shift.resize(ghost_shift.size() + count, Vec3{});
  }

 private:
  // refresh_ghosts across a sliding boundary: the image offset and streaming velocity of
  // the ghost's z layer are added (a separate loop, kept out of line, so that the plain
  // one keeps its cost and stays inlined where it is called)
  [[gnu::noinline]] void refresh_sheared_ghosts() noexcept {
    const std::size_t ng = n_ghost();
    for (std::size_t g = 0; g < ng; ++g) {
      const std::uint32_t o = ghost_owner[g];
      const double s = ShearImages::layer(ghost_shift[g]);
      x[n_owned + g] = x[o] + ghost_shift[g] + Vec3{s * shear.offset, 0.0, 0.0};
      v[n_owned + g] = v[o] + Vec3{s * shear.velocity, 0.0, 0.0};
      omega[n_owned + g] = omega[o];
    }
  }
  // The capacity of `a` set to n (at least its size), unless it lies within [n, 1.25 n + 64].
  template <class T>
  static void fit_capacity(std::vector<T>& a, std::size_t n) {
    n = std::max(n, a.size());
    if (a.capacity() < n) {
      a.reserve(n);
    } else if (a.capacity() > n + n / 4 + 64) {
      std::vector<T> fitted;
      fitted.reserve(n);
      fitted.assign(a.begin(), a.end());
      a.swap(fitted);
    }
  }
  // a[k] = old a[order[k]] in place, following each cycle of the permutation once: every
  // element is read once and written once, into the slot just read (in cache); `done`
  // (one byte per element, any content on entry) marks the slots already written. `order`
  // must be a permutation of [0, n) (cell_sort_order's is); anything else throws.
  // `a` keeps its capacity (ghosts follow).
  template <class T>
  static void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<std::uint8_t>& done) {
    const std::size_t n = order.size();
    std::fill(done.begin(), done.end(), std::uint8_t{0});
    for (std::size_t start = 0; start < n; ++start) {
      if (done[start]) continue;
      const T first = a[start];
      std::size_t k = start;
      for (;;) {
        done[k] = 1;
        const std::size_t src = order[k];
        if (src == start) break;
        if (src >= n || done[src]) throw std::invalid_argument("Particles::permute_owned: order is not a permutation");
        a[k] = a[src];
        k = src;
      }
      a[k] = first;
    }
  }
  void resize_entries(std::size_t n) {
    visit_entry_arrays([n](auto& a) { a.resize(n); });
  }
};

}  // namespace cgcm::dem
