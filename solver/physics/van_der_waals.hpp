#pragma once
// Van der Waals attraction between two spheres (Hamaker 1937), paper eq. (2.9).
// Pure functions of the pair geometry; the DEM cohesion evaluators and the
// modified-model solver (eqs. 2.11-2.12) both build on these.

#include <type_traits>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // lane vectors by value between inline functions only

namespace cgcm::physics {

// F_vdw(A, s), eq. (2.9): magnitude of the attractive force between spheres of radii
// r_i, r_k whose surfaces are a distance s > 0 apart, Hamaker constant A [J].
// For s << r this tends to A r* / (6 s^2) (= A d / (24 s^2) for equal spheres, eq. 3.25).
// T = double, or a lane vector of doubles (vdw_force<V>: one pair per lane, the same
// operations in the same order on each lane).
template <class T = double>
[[nodiscard, gnu::always_inline]] constexpr T vdw_force(double hamaker, std::type_identity_t<T> s, std::type_identity_t<T> r_i,
                                    std::type_identity_t<T> r_k) noexcept {
  // Hamaker's F = (A/3) 2 r_i r_k D / (s^2 (2(r_i + r_k) + s)^2) [s(2(r_i + r_k) + s) / (D^2 -
  // (r_i - r_k)^2) - 1]^2, D = r_i + r_k + s the centre distance. The bracket is
  // -4 r_i r_k / (D^2 - (r_i - r_k)^2) exactly, so with a = D^2 - (r_i - r_k)^2 =
  // (2 r_i + s)(2 r_k + s) and b = D^2 - (r_i + r_k)^2 = s (2 (r_i + r_k) + s)
  //   F = (32/3) A (r_i r_k)^3 D / (a b)^2:
  // one division, no cancellation as s grows (the bracket's 1 - 1 form lost digits there).
  const T D = r_i + r_k + s;
  const T a = (2.0 * r_i + s) * (2.0 * r_k + s);
  const T b = s * (D + r_i + r_k);
  const T rr = r_i * r_k;
  const T ab = a * b;
  return (32.0 / 3.0) * hamaker * (rr * rr * rr) * D / (ab * ab);
}

// Cut-off separation of eq. (2.8): s_max = (r_i + r_k) / 4 (Aarons & Sundaresan 2006).
[[nodiscard]] constexpr double vdw_cutoff(double r_i, double r_k) noexcept { return 0.25 * (r_i + r_k); }

}  // namespace cgcm::physics

#pragma GCC diagnostic pop
