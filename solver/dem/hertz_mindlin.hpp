#pragma once
// Normal and tangential parts of the contact law, eqs. (2.3)-(2.7), with the readings of
// errata #10-#12: n points from j to i, v_ij = v_i - v_j, t_ij = int v_ij^t dt, and every
// damping term opposes the relative motion (beta <= 0). Forces are those on particle i.
// Each part implements the contract of contact.hpp (force and elastic_energy of a
// Contact); the scalar forms below it are the formulas themselves, kept for direct use.
#include <cmath>
#include <type_traits>

#include "solver/dem/contact.hpp"
#include "solver/dem/material.hpp"
#include "solver/math/lanes.hpp"
#include "solver/math/vec3.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // lane vectors by value between inline functions only

namespace cgcm::dem {

// Hertz spring with viscoelastic damping, eq. (2.3) with S_n of eq. (2.6b).
struct HertzNormal {
  static constexpr double range_factor = 1.0;
  struct Params {};  // everything comes from the materials
  [[no_unique_address]] Params params{};

  // elastic = (4/3) Y* sqrt(r*) delta^{3/2}; sqrt_r_delta, sqrt_srd_m reused by Mindlin
  using Result = NormalResult;
  template <class T>
  [[nodiscard, gnu::always_inline]] static NormalResultOf<T> force(const ContactOf<T>& k) noexcept {
    return force(*k.pc, k.delta, k.r_eff, k.m_eff, k.vn);
  }
  [[nodiscard]] static double elastic_energy(const Contact& k) noexcept {
    return elastic_energy(*k.pc, k.delta, k.r_eff);
  }

  // vn = (v_i - v_j) . n  (< 0 while approaching). T = double or lanes::V4 (one pair per
  // lane), C = PairConstants or LanePairConstants<T>.
  template <class C, class T>
  [[nodiscard, gnu::always_inline]] static NormalResultOf<T> force(const C& c, T delta, std::type_identity_t<T> r_eff,
                                               std::type_identity_t<T> m_eff, std::type_identity_t<T> vn) noexcept {
    const T srd = lanes::sqrt(r_eff * delta);
    const T elastic = 4.0 / 3.0 * c.y_eff * srd * delta;
    // 2 sqrt(5/6) beta sqrt(S_n m*) v_n with S_n = 2 Y* sqrt(r* delta), eqs. (2.3), (2.6b)
    const T q = lanes::sqrt(srd * m_eff);
    const T damping = c.damp_n * q * vn;
    return {elastic, elastic + damping, srd, q};
  }
  // Energy stored in the spring, the integral of the elastic force: (8/15) Y* sqrt(r*) delta^{5/2}.
  [[nodiscard]] static double elastic_energy(const PairConstants& c, double delta, double r_eff) noexcept {
    return 8.0 / 15.0 * c.y_eff * std::sqrt(r_eff) * delta * delta * std::sqrt(delta);
  }
};

// Which normal force the Coulomb cap of eq. (2.4) uses.
enum class CoulombCap {
  total_normal,   // mu_p |f_n| with f_n the full eq. (2.3) (elastic + damping): the paper's reading, default
  elastic_normal  // mu_p times the elastic Hertz part only
};

// Frictionless contacts: no tangential force, no history storage.
struct NoTangential {
  static constexpr bool active = false;
  static constexpr bool has_history = false;
  static constexpr double range_factor = 1.0;
  struct Params {};
  [[no_unique_address]] Params params{};
};

// Mindlin spring with history and Coulomb cap, eqs. (2.4), (2.7). The stored displacement
// t_ij is first rotated into the current tangent plane keeping its length (LIGGGHTS
// `tangential history`), then incremented by v_t dt. When the trial force exceeds the cap
// the force is scaled onto the cap and t_ij is reset to the displacement that gives it
// (spring + damping = capped force), so |f_t| <= mu_p |f_n| holds at every step.
struct MindlinTangential {
  static constexpr bool active = true;
  static constexpr bool has_history = true;
  static constexpr double range_factor = 1.0;
  struct Params {
    CoulombCap cap = CoulombCap::total_normal;
  };
  [[no_unique_address]] Params params{};

  template <class T>
  [[nodiscard, gnu::always_inline]] lanes::vec3_t<T> force(const ContactOf<T>& k, const NormalResultOf<T>& fn,
                                       lanes::vec3_t<T>& history) const noexcept {
    return force(*k.pc, k.n, k.vt, fn.sqrt_r_delta, fn.sqrt_srd_m, fn.elastic, fn.total, k.dt, history);
  }
  // Energy held by the spring now: (1/2) S_t |t|^2, S_t = 8 G* sqrt(r* delta) (eq. 2.7b),
  // whose gradient in t is minus the spring force -S_t t. This is the incremental-spring
  // reading (LIGGGHTS, LAMMPS): the work the spring returns if unloaded at the present
  // stiffness. No exact potential exists: S_t changes with delta while t is integrated
  // from v_t (eq. 2.4), so E_kin + (1/2) S_t |t|^2 changes by the stiffness work
  // int (1/2) |t|^2 dS_t, and the Coulomb cap dissipates on top of that.
  [[nodiscard]] double elastic_energy(const Contact& k, const Vec3& history) const noexcept {
    return 0.5 * (8.0 * k.pc->g_eff * std::sqrt(k.r_eff * k.delta)) * norm2(history);
  }

  // sqrt_srd_m = sqrt(sqrt(r* delta) m*) from the normal part. T = double or lanes::V4
  // (one pair per lane: each `if` below is lanes::apply_if, both sides selected per lane).
  template <class C, class T>
  [[nodiscard, gnu::always_inline]] lanes::vec3_t<T> force(const C& c, const lanes::vec3_t<T>& n, const lanes::vec3_t<T>& vt,
                                       T sqrt_r_delta, std::type_identity_t<T> sqrt_srd_m,
                                       std::type_identity_t<T> fn_elastic, std::type_identity_t<T> fn_total,
                                       double dt, lanes::vec3_t<T>& history) const noexcept {
    using V = lanes::vec3_t<T>;
    const T h2 = norm2(history);
    lanes::apply_if(h2 > 0.0, [&](V& h) {
      const T hn = dot(h, n);
      h -= hn * n;
      // rescale to the old length: 1/sqrt(1 - x), x = hn^2/h2; x is tiny (the normal turns
      // little in a step) and the series is exact to 1e-12 below x = 1e-4
      const T x = hn * hn / h2;
      const auto series = x < 1e-4;
      lanes::apply_if(series, [&](V& g) { g *= 1.0 + x * (0.5 + 0.375 * x); }, h);
      lanes::apply_if(lanes::both(!series, x < 1.0), [&](V& g) { g *= 1.0 / lanes::sqrt(1.0 - x); }, h);
    }, history);
    history += dt * vt;
    const T s_t = 8.0 * c.g_eff * sqrt_r_delta;  // eq. (2.7b), errata #10
    const T c_t = c.damp_t * sqrt_srd_m;         // 2 sqrt(5/6) beta sqrt(S_t m*) <= 0
    V ft = -s_t * history + c_t * vt;
    const T fn = params.cap == CoulombCap::total_normal ? fn_total : fn_elastic;
    const T cap = c.friction * lanes::abs(fn);
    const T ft2 = norm2(ft);
    lanes::apply_if(ft2 > cap * cap, [&](V& f, V& h) {  // sliding, eq. (2.4) second line
      f *= cap / lanes::sqrt(ft2);
      h = (-1.0 / s_t) * (f - c_t * vt);
    }, ft, history);
    return ft;
  }
};

}  // namespace cgcm::dem

#pragma GCC diagnostic pop
