#pragma once
// Van der Waals attraction between two spheres (Hamaker 1937), paper eq. (2.9).
// Pure functions of the pair geometry; the DEM cohesion evaluators and the
// modified-model solver (eqs. 2.11-2.12) both build on these.

namespace cgcm::physics {

// F_vdw(A, s), eq. (2.9): magnitude of the attractive force between spheres of radii
// r_i, r_k whose surfaces are a distance s > 0 apart, Hamaker constant A [J].
// For s << r this tends to A r* / (6 s^2) (= A d / (24 s^2) for equal spheres, eq. 3.25).
[[nodiscard]] constexpr double vdw_force(double hamaker, double s, double r_i, double r_k) noexcept {
  const double rs = r_i + r_k;
  const double two_rs_s = 2.0 * rs + s;
  const double rd = r_i - r_k;
  const double bracket = s * two_rs_s / ((rs + s) * (rs + s) - rd * rd) - 1.0;
  return hamaker / 3.0 * (2.0 * r_i * r_k * (rs + s)) / (s * s * two_rs_s * two_rs_s) * bracket * bracket;
}

// Cut-off separation of eq. (2.8): s_max = (r_i + r_k) / 4 (Aarons & Sundaresan 2006).
[[nodiscard]] constexpr double vdw_cutoff(double r_i, double r_k) noexcept { return 0.25 * (r_i + r_k); }

}  // namespace cgcm::physics
