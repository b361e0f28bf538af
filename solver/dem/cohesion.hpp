#pragma once
// van der Waals cohesion between near or touching neighbours: plain model eq. (2.8) and
// the modified soft-particle model eq. (2.10). Each returns the attractive magnitude f_v
// for a surface gap s (s <= 0 when overlapping); the force on i is -f_v n (n from k to i).
// Pairs interact up to s_max = (r_i + r_k)/4, so the neighbour range is 1.25 (r_i + r_k).
#include <stdexcept>

#include "solver/physics/van_der_waals.hpp"

namespace cgcm::dem {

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
  [[nodiscard]] double force(double s, double r_i, double r_k) const noexcept {
    return physics::vdw_force(params.hamaker, s > params.s_min ? s : params.s_min, r_i, r_k);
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
  [[nodiscard]] double force(double s, double r_i, double r_k) const noexcept {
    if (s <= params.s_min_soft)
      return physics::vdw_force(params.theta * params.hamaker_real, params.s_min_real, r_i, r_k);
    return physics::vdw_force(params.hamaker_real, s - params.s_o, r_i, r_k);
  }
};

}  // namespace cgcm::dem
