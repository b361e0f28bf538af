#pragma once
// van der Waals cohesion between near or touching neighbours: plain model eq. (2.8) and
// the modified soft-particle model eq. (2.10). Each returns the attractive magnitude f_v
// for a surface gap s (s <= 0 when overlapping); the force on i is -f_v n (n from k to i).
// Pairs interact up to s_max = (r_i + r_k)/4, so the neighbour range is 1.25 (r_i + r_k).
// Contract of contact.hpp: force(Contact) and elastic_energy(Contact), the potential
// U(s) = -int_s^{s_max} f_v ds' (<= 0, zero at the range limit: minus the work the
// attraction does as the pair closes from s_max to s), so that f . n = -f_v = dU/d(delta).
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "solver/dem/contact.hpp"
#include "solver/math/lanes.hpp"
#include "solver/physics/van_der_waals.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // lane vectors by value between inline functions only

namespace cgcm::dem {

// Hamaker's sphere-sphere potential (Hamaker 1937), the closed-form antiderivative of
// eq. (2.9): dU_H/ds = F_vdw(A, s). With D = r_i + r_k + s the centre distance,
//   U_H = -(A/6) [2 r_i r_k/(D^2 - (r_i+r_k)^2) + 2 r_i r_k/(D^2 - (r_i-r_k)^2)
//                 + ln((D^2 - (r_i+r_k)^2)/(D^2 - (r_i-r_k)^2))],
// with D^2 - (r_i+r_k)^2 = s (2(r_i+r_k) + s) written without cancellation, as in
// physics::vdw_force.
[[nodiscard]] inline double hamaker_potential(double hamaker, double s, double r_i, double r_k) noexcept {
  const double rs = r_i + r_k, rd = r_i - r_k;
  const double near = s * (2.0 * rs + s);            // D^2 - (r_i + r_k)^2
  const double far = (rs + s) * (rs + s) - rd * rd;  // D^2 - (r_i - r_k)^2
  const double two_rr = 2.0 * r_i * r_k;
  return -hamaker / 6.0 * (two_rr / near + two_rr / far + std::log(near / far));
}

// Potential of a force F_vdw(A, s - shift) for s > s_sat, saturated at f_sat below, cut
// at s_max: U(s) = -int_s^{s_max} f ds' (the form of both eqs. 2.8 and 2.10).
[[nodiscard]] inline double saturated_vdw_potential(double hamaker, double shift, double s_sat, double f_sat,
                                                    double s, double r_i, double r_k) noexcept {
  const double s_max = physics::vdw_cutoff(r_i, r_k);
  if (s >= s_max) return 0.0;
  const double u_max = hamaker_potential(hamaker, s_max - shift, r_i, r_k);
  if (s > s_sat) return hamaker_potential(hamaker, s - shift, r_i, r_k) - u_max;
  return hamaker_potential(hamaker, s_sat - shift, r_i, r_k) - u_max - f_sat * (s_sat - s);
}

struct NoCohesion {
  static constexpr bool active = false;
  static constexpr double range_factor = 1.0;  // neighbour range / (r_i + r_k)
  struct Params {};
  [[no_unique_address]] Params params{};
};

// eq. (2.8): F_vdw(A, s) for s_min < s < s_max, saturated at F_vdw(A, s_min) below
// (also in contact).
struct PlainVdw {
  static constexpr bool active = true;
  static constexpr double range_factor = 1.25;
  struct Params {
    double hamaker = 1e-19;  // A [J]
    double s_min = 1e-9;     // [m]
  };
  [[no_unique_address]] Params params{};

  static void validate(const Params& p) {
    if (!(p.hamaker >= 0.0) || !(p.s_min > 0.0))
      throw std::invalid_argument("PlainVdw: need hamaker >= 0 and s_min > 0");
  }
  // T = double or lanes::V4 (one pair per lane)
  template <class T>
  [[nodiscard, gnu::always_inline]] T force(T s, std::type_identity_t<T> r_i, std::type_identity_t<T> r_k) const noexcept {
    return physics::vdw_force<T>(params.hamaker, lanes::select(s > params.s_min, s, lanes::splat<T>(params.s_min)),
                                 r_i, r_k);
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] T force(const ContactOf<T>& c) const noexcept { return force<T>(-c.delta, c.r_i, c.r_j); }
  // exact: Hamaker's potential above s_min, linear (the saturated force) below
  [[nodiscard]] double elastic_energy(const Contact& c) const noexcept {
    const double f_sat = physics::vdw_force(params.hamaker, params.s_min, c.r_i, c.r_j);
    return saturated_vdw_potential(params.hamaker, 0.0, params.s_min, f_sat, -c.delta, c.r_i, c.r_j);
  }
};

// eq. (2.10): F_vdw(A^R, s - s_o) for s_min^S < s < s_max, F_vdw(A^S, s_min^R) below, with
// A^S = theta A^R, theta = (Y^S/Y^R)^{2/5}. s_min^S and s_o come from eqs. (2.11)-(2.12)
// (solved elsewhere; Table 1: 1.641e-7 m and 1.548e-7 m for Y^S = 1e6, Y^R = 7e10 Pa).
struct ModifiedVdw {
  static constexpr bool active = true;
  static constexpr double range_factor = 1.25;
  struct Params {
    double hamaker_real = 1e-19;   // A^R [J]
    double theta = 0.0;            // (Y^S/Y^R)^{2/5}
    double s_min_real = 1e-9;      // s_min^R [m]
    double s_min_soft = 1.641e-7;  // s_min^S [m]
    double s_o = 1.548e-7;         // [m]
  };
  [[no_unique_address]] Params params{};

  static void validate(const Params& p) {
    if (!(p.hamaker_real >= 0.0) || !(p.theta > 0.0) || !(p.s_min_real > 0.0) || !(p.s_o >= 0.0) ||
        !(p.s_min_soft > p.s_o))
      throw std::invalid_argument("ModifiedVdw: need A^R >= 0, theta > 0, s_min^R > 0, s_min^S > s_o >= 0");
  }
  // T = double or lanes::V4 (one pair per lane: both branches, selected per lane)
  template <class T>
  [[nodiscard, gnu::always_inline]] T force(T s, std::type_identity_t<T> r_i, std::type_identity_t<T> r_k) const noexcept {
    return lanes::choose(
        s <= params.s_min_soft,
        [&] {
          return physics::vdw_force<T>(params.theta * params.hamaker_real, lanes::splat<T>(params.s_min_real), r_i,
                                       r_k);
        },
        [&] { return physics::vdw_force<T>(params.hamaker_real, s - params.s_o, r_i, r_k); });
  }
  template <class T>
  [[nodiscard, gnu::always_inline]] T force(const ContactOf<T>& c) const noexcept { return force<T>(-c.delta, c.r_i, c.r_j); }
  // exact as well: above s_min^S the force is Hamaker's shifted by s_o, so its potential
  // is Hamaker's at s - s_o; below, linear in the saturated force F_vdw(A^S, s_min^R)
  [[nodiscard]] double elastic_energy(const Contact& c) const noexcept {
    const double f_sat = physics::vdw_force(params.theta * params.hamaker_real, params.s_min_real, c.r_i, c.r_j);
    return saturated_vdw_potential(params.hamaker_real, params.s_o, params.s_min_soft, f_sat, -c.delta, c.r_i,
                                   c.r_j);
  }
};

}  // namespace cgcm::dem

#pragma GCC diagnostic pop
