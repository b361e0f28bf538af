#pragma once
// The one contract between the force kernel and the parts of a contact law (LAMMPS
// granular sub-models, MercuryDPM Interaction<Normal, Friction, Adhesive>): the kernel
// computes the pair's geometry and kinematics once into a `Contact`; each part reads it
// and returns only its force; the kernel adds the forces, applies Newton's third law and
// the torque of the tangential force (arms a_i, a_j), and owns the history storage.
//
// Roles (checked by the concepts below, so a new part fails at compile time, not at run):
//   normal      NormalResult force(const Contact&) const        touching pairs (delta > 0)
//               double elastic_energy(const Contact&) const
//   tangential  Vec3 force(const Contact&, const NormalResult&, Vec3& history) const
//               double elastic_energy(const Contact&, const Vec3& history) const
//               touching pairs; the force on i, in the tangent plane; `history` is the
//               pair's stored Vec3 (ContactHistory holds one per pair, so only this role
//               may have one)
//   cohesion    double force(const Contact&) const       attractive magnitude: -f n on i
//               double elastic_energy(const Contact&) const    every pair within range
// Every part declares `range_factor` (interaction range / (r_i + r_j), 1 for contact-only
// parts); tangential and cohesion parts declare `active` (false: the empty part, which
// the kernel skips at compile time) and the tangential one `has_history`.
// elastic_energy is the potential whose derivative is the part's elastic force:
// f . n = dU/d(delta) along the normal, f_t = -dU/dt in the tangent plane.
#include <concepts>
#include <type_traits>

#include "solver/dem/material.hpp"
#include "solver/math/lanes.hpp"
#include "solver/math/vec3.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // lane vectors by value between inline functions only

namespace cgcm::dem {

// Lane constants: PairConstants' fields that the formulas read, one material pair per lane
// (the kernel gathers them; lanes.hpp). The parts' formulas take either (`C::y_eff` ...).
template <class T>
struct LanePairConstants {
  T y_eff, g_eff, friction, damp_n, damp_t;
};

// The number type T is double (Contact: one pair, what every part must accept) or a lane
// vector lanes::V4 (ContactOf<V4>: four pairs, lane l = pair l, for the lane kernel, which
// uses it when the law's parts are written generically, as Hertz, Mindlin and vdW are).
// No default member initializers on the scalars: the kernel builds one per pair in range
// and zeroing the kinematic fields of every one costs ~1 % of the kernel's instructions
// (callgrind); contact_geometry and contact_kinematics set what each phase promises.
template <class T>
struct ContactOf {
  using Real = T;
  using Vec = lanes::vec3_t<T>;
  using Constants = std::conditional_t<std::is_same_v<T, double>, PairConstants, LanePairConstants<T>>;
  // geometry: set for every pair within the law's range
  Vec n;            // unit normal from j to i
  T delta;          // overlap r_i + r_j - |x_i - x_j| (< 0: surface gap s = -delta)
  T r_i, r_j;
  // kinematics: set for touching pairs (delta > 0) only, indeterminate otherwise
  const Constants* pc;  // the material pair's constants, eqs. (2.5)-(2.7)
  T r_eff, m_eff;       // r* = r_i r_j / (r_i + r_j), m* = m_i m_j / (m_i + m_j)
  T vn;             // (v_i - v_j) . n (< 0 approaching; the spin adds nothing to it)
  Vec v_ij;         // relative velocity of the contact point (spin included with rotation)
  Vec vt;           // its tangential part v_ij - (v_ij . n) n (tangential parts only)
  T a_i, a_j;       // arms: R_i = -a_i n, R_j = +a_j n, a = r - delta/2 (one point)
  double dt;        // history increment of this evaluation (0 when forces are refreshed)
};
using Contact = ContactOf<double>;

// What the normal part hands to the tangential one (Mindlin's stiffness, damping and
// Coulomb cap are built from Hertz's quantities, eqs. 2.4, 2.7). A non-Hertz normal part
// fills sqrt_r_delta = sqrt(r* delta) and sqrt_srd_m = sqrt(sqrt(r* delta) m*) if it is
// to be combined with MindlinTangential.
template <class T>
struct NormalResultOf {
  T elastic{};       // elastic normal force along n (> 0 repulsive)
  T total{};         // elastic + damping, along n: the force on i is total * n
  T sqrt_r_delta{};  // sqrt(r* delta)
  T sqrt_srd_m{};    // sqrt(sqrt(r* delta) m*)
};
using NormalResult = NormalResultOf<double>;

// Geometry of a pair from d = x_i - x_j and |d| (the kernel has both).
template <class T>
[[nodiscard]] inline ContactOf<T> contact_geometry(const lanes::vec3_t<T>& d, T dist, std::type_identity_t<T> r_i,
                                                   std::type_identity_t<T> r_j) noexcept {
  ContactOf<T> c;
  c.n = (1.0 / dist) * d;
  c.delta = (r_i + r_j) - dist;
  c.r_i = r_i;
  c.r_j = r_j;
  return c;
}

// r* and m* of a pair (the one formula; constant for equal particles, which the lane
// kernel then evaluates once).
template <class T>
[[nodiscard, gnu::always_inline]] inline T effective_radius(T r_i, std::type_identity_t<T> r_j) noexcept {
  return r_i * r_j / (r_i + r_j);
}
template <class T>
[[nodiscard, gnu::always_inline]] inline T effective_mass(T inv_m_i, std::type_identity_t<T> inv_m_j) noexcept {
  return 1.0 / (inv_m_i + inv_m_j);
}

// Kinematics of a touching pair with its r* and m*; Rotation adds the spin to v_ij,
// Tangential computes v_ij and vt at all (a law without a tangential part reads neither).
template <bool Rotation, bool Tangential, class T>
[[gnu::always_inline]] inline void contact_kinematics_given(ContactOf<T>& c, const typename ContactOf<T>::Constants& pc,
                                                      std::type_identity_t<T> r_eff, std::type_identity_t<T> m_eff,
                                                      const lanes::vec3_t<T>& v_i, const lanes::vec3_t<T>& v_j,
                                                      [[maybe_unused]] const lanes::vec3_t<T>& w_i,
                                                      [[maybe_unused]] const lanes::vec3_t<T>& w_j,
                                                      double dt) noexcept {
  c.pc = &pc;
  c.r_eff = r_eff;
  c.m_eff = m_eff;
  const lanes::vec3_t<T> vij = v_i - v_j;
  c.vn = dot(vij, c.n);
  c.a_i = c.r_i - 0.5 * c.delta;
  c.a_j = c.r_j - 0.5 * c.delta;
  c.dt = dt;
  if constexpr (Tangential) {
    c.v_ij = vij;
    if constexpr (Rotation) c.v_ij -= cross(c.a_i * w_i + c.a_j * w_j, c.n);
    c.vt = c.v_ij - dot(c.v_ij, c.n) * c.n;
  }
}

// The same from the two inverse masses (every caller but the lane kernel of equal particles).
template <bool Rotation, bool Tangential, class T>
[[gnu::always_inline]] inline void contact_kinematics(ContactOf<T>& c, const typename ContactOf<T>::Constants& pc,
                                                      std::type_identity_t<T> inv_m_i, std::type_identity_t<T> inv_m_j,
                                                      const lanes::vec3_t<T>& v_i, const lanes::vec3_t<T>& v_j,
                                                      const lanes::vec3_t<T>& w_i, const lanes::vec3_t<T>& w_j,
                                                      double dt) noexcept {
  contact_kinematics_given<Rotation, Tangential>(c, pc, effective_radius(c.r_i, c.r_j),
                                                 effective_mass(inv_m_i, inv_m_j), v_i, v_j, w_i, w_j, dt);
}

template <class P>
concept NormalPart = requires(const P& p, const Contact& c) {
  { P::range_factor } -> std::convertible_to<double>;
  { p.force(c) } -> std::same_as<NormalResult>;
  { p.elastic_energy(c) } -> std::convertible_to<double>;
};

template <class P>
concept TangentialPart = requires {
  { P::range_factor } -> std::convertible_to<double>;
  { P::active } -> std::convertible_to<bool>;
  { P::has_history } -> std::convertible_to<bool>;
} && (!P::active || requires(const P& p, const Contact& c, const NormalResult& fn, Vec3& h) {
  { p.force(c, fn, h) } -> std::same_as<Vec3>;
  { p.elastic_energy(c, h) } -> std::convertible_to<double>;
});

template <class P>
concept CohesionPart = requires {
  { P::range_factor } -> std::convertible_to<double>;
  { P::active } -> std::convertible_to<bool>;
} && (!P::active || requires(const P& p, const Contact& c) {
  { p.force(c) } -> std::convertible_to<double>;
  { p.elastic_energy(c) } -> std::convertible_to<double>;
});

}  // namespace cgcm::dem

#pragma GCC diagnostic pop
