#pragma once
// Homogeneous simple shear through the Lees-Edwards boundary (periodic_box.hpp): the
// streaming profile u_s = gamma_dot (z - L_z/2) e_x, and what is measured relative to it:
// the granular temperature of eq. (2.16) and the stress tensor of eq. (2.15) over the box.
// Without shear (gamma_dot = 0) u_s = 0 and these are the plain whole-box quantities.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "solver/dem/pair_force.hpp"
#include "solver/dem/particles.hpp"
#include "solver/dem/periodic_box.hpp"

namespace cgcm::dem {

// Mean spin of the streaming flow: half its vorticity, (1/2) curl u_s = (gamma_dot/2) e_y
// for u_x = gamma_dot z (the -gamma_dot/2 often quoted is for a gradient along y, where
// the vorticity points along -z).
[[nodiscard]] inline Vec3 streaming_spin(const PeriodicBox& box) noexcept { return {0.0, 0.5 * box.shear_rate, 0.0}; }

// Add the streaming profile (and, with rotation, its mean spin) to the owned particles:
// the start of a sheared run, so that the images across the sliding faces move with the
// particles next to them from the first step.
inline void add_streaming_profile(Particles& p, const PeriodicBox& box, bool rotation) noexcept {
  const Vec3 spin = streaming_spin(box);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.v[i] += box.streaming_velocity(p.x[i].z);
    if (rotation) p.omega[i] += spin;
  }
}

// Peculiar velocity c_i = v_i - u_s(z_i). Invariant under the sliding wrap (z and u_x
// change together), so it may be taken at unwrapped positions.
[[nodiscard]] inline Vec3 peculiar_velocity(const Particles& p, const PeriodicBox& box, std::size_t i) noexcept {
  return p.v[i] - box.streaming_velocity(p.x[i].z);
}

// T = <|c - <c>|^2> / 3, eq. (2.16) with u_s the imposed profile (errata #2's 1/N).
[[nodiscard]] inline double peculiar_temperature(const Particles& p, const PeriodicBox& box) noexcept {
  Vec3 mean{};
  for (std::size_t i = 0; i < p.n_owned; ++i) mean += peculiar_velocity(p, box, i);
  mean *= 1.0 / static_cast<double>(p.n_owned);
  double s = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) s += norm2(peculiar_velocity(p, box, i) - mean);
  return s / (3.0 * static_cast<double>(p.n_owned));
}

// Whether the flow is the imposed one: the mean peculiar velocity of n equal z layers
// (zero for homogeneous shear; a shear band or a plug shows as a layered mean c_x), and the
// temperature relative to those layer means, which is eq. (2.16) with the local u_s when
// the profile is not linear. Layers by the wrapped z (c does not change in the wrap).
struct LayerProfile {
  std::vector<Vec3> mean_c;  // per layer, bottom to top [m/s]
  double temperature_local = 0.0;  // [m^2/s^2]
};

[[nodiscard]] inline LayerProfile layer_profile(const Particles& p, const PeriodicBox& box, std::size_t n_layers) {
  LayerProfile r;
  r.mean_c.assign(n_layers, Vec3{});
  std::vector<double> count(n_layers, 0.0);
  std::vector<std::size_t> layer(p.n_owned);
  const double lz = box.length.z;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double z = p.x[i].z - lz * std::floor(p.x[i].z / lz);
    layer[i] = std::min(n_layers - 1, static_cast<std::size_t>(z / lz * static_cast<double>(n_layers)));
    r.mean_c[layer[i]] += peculiar_velocity(p, box, i);
    count[layer[i]] += 1.0;
  }
  for (std::size_t k = 0; k < n_layers; ++k)
    if (count[k] > 0.0) r.mean_c[k] *= 1.0 / count[k];
  for (std::size_t i = 0; i < p.n_owned; ++i)
    r.temperature_local += norm2(peculiar_velocity(p, box, i) - r.mean_c[layer[i]]);
  r.temperature_local /= 3.0 * static_cast<double>(p.n_owned);
  return r;
}

// The owned particles' total mass [kg].
[[nodiscard]] inline double particle_mass(const Particles& p) noexcept {
  double m = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) m += p.mass[i];
  return m;
}

// Stress tensor of the whole box, eq. (2.15), compression positive, row-major [a][b]:
// sigma = (1/V) [sum over recorded pairs r_ij (x) f_ij + sum_i m_i c_i (x) c_i]
// (each pair once, as System::step_and_record lists them; kinetic part relative to u_s).
// Pressure p = tr(sigma)/3; shear stress of the imposed flow tau = -sigma_xz (> 0: the
// material resists u_x = gamma_dot z with tau = mu_s gamma_dot, eq. 3.9).
struct StressTensor {
  std::array<std::array<double, 3>, 3> contact{}, kinetic{};
  [[nodiscard]] double total(int a, int b) const noexcept {
    return contact[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] +
           kinetic[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
  }
  [[nodiscard]] double pressure() const noexcept { return (total(0, 0) + total(1, 1) + total(2, 2)) / 3.0; }
  [[nodiscard]] double shear_stress() const noexcept { return -0.5 * (total(0, 2) + total(2, 0)); }
};

[[nodiscard]] inline StressTensor stress_tensor(const Particles& p, std::span<const PairForce> pairs,
                                                const PeriodicBox& box) noexcept {
  StressTensor s;
  const double inv_v = 1.0 / box.volume();
  for (const PairForce& q : pairs)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        s.contact[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] += inv_v * q.r_ij[a] * q.f_ij[b];
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 c = peculiar_velocity(p, box, i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        s.kinetic[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] += inv_v * p.mass[i] * c[a] * c[b];
  }
  return s;
}

}  // namespace cgcm::dem
