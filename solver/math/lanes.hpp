#pragma once
// Lanes of doubles for kernels that evaluate one formula on several independent items at
// once (the DEM pair kernel): V4 = four doubles (solver/math/simd.hpp, with the clones of
// CGCM_SIMD_CLONES and why they give the same bits), Vec3V = a Vec3 of V4 (lane l is the
// Vec3 of item l), and the few helpers that let one source serve both a double and a V4:
//   sqrt, abs, select(mask, a, b), both(m1, m2), splat<T>(double), choose and apply_if.
// A formula written once gives the same bits per lane as its double instantiation. The Vec3V
// operators repeat Vec3's operation order (dot = x x' + y y' + z z', cross as vec3.hpp).
// apply_if(cond, f, refs...) is the branch `if (cond) f(refs...)` for a bool and, for a lane
// mask, f on copies of refs then a per-lane select: both sides computed, never anything else.
#include <cmath>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>

#include "solver/math/simd.hpp"
#include "solver/math/vec3.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // V4 by value between inline functions only

namespace cgcm::lanes {

inline constexpr int width = 4;
using simd::V2;
using simd::V4;
using simd::load;
using simd::splat;
using simd::store;
using M4 = decltype(V4{} < V4{});  // lane mask: all bits set where true

template <class T>
inline constexpr bool is_lane = std::is_same_v<T, V4>;

[[nodiscard, gnu::always_inline]] inline double sqrt(double a) noexcept { return std::sqrt(a); }
// correctly rounded per lane, as std::sqrt (IEEE 754 square root); with -fno-math-errno
// (cgcm_dem) GCC makes the four one vsqrtpd in the AVX clone, two sqrtpd in the baseline
[[nodiscard, gnu::always_inline]] inline V4 sqrt(const V4& a) noexcept {
  return V4{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
}
[[nodiscard, gnu::always_inline]] inline double abs(double a) noexcept { return std::fabs(a); }
// the sign bit cleared, as std::fabs
[[nodiscard, gnu::always_inline]] inline V4 abs(const V4& a) noexcept {
  using U4 = unsigned long long __attribute__((vector_size(32)));
  U4 u;
  std::memcpy(&u, &a, sizeof u);
  u &= ~(U4{} + (1ULL << 63));
  V4 r;
  std::memcpy(&r, &u, sizeof r);
  return r;
}

// A Vec3 of lanes; the operators as Vec3's, lane by lane.
struct Vec3V {
  V4 x, y, z;
  [[gnu::always_inline]] Vec3V& operator+=(const Vec3V& o) noexcept { x += o.x; y += o.y; z += o.z; return *this; }
  [[gnu::always_inline]] Vec3V& operator-=(const Vec3V& o) noexcept { x -= o.x; y -= o.y; z -= o.z; return *this; }
  template <class S>
  [[gnu::always_inline]] Vec3V& operator*=(const S& s) noexcept { x *= s; y *= s; z *= s; return *this; }
};
[[gnu::always_inline]] inline Vec3V operator+(Vec3V a, const Vec3V& b) noexcept { return a += b; }
[[gnu::always_inline]] inline Vec3V operator-(Vec3V a, const Vec3V& b) noexcept { return a -= b; }
[[gnu::always_inline]] inline Vec3V operator-(const Vec3V& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class S>
[[gnu::always_inline]] inline Vec3V operator*(const S& s, Vec3V a) noexcept { return a *= s; }
[[gnu::always_inline]] inline V4 dot(const Vec3V& a, const Vec3V& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[gnu::always_inline]] inline Vec3V cross(const Vec3V& a, const Vec3V& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[gnu::always_inline]] inline V4 norm2(const Vec3V& a) noexcept { return dot(a, a); }

template <class T>
struct vec3_of {
  using type = Vec3;
};
template <>
struct vec3_of<V4> {
  using type = Vec3V;
};
template <class T>
using vec3_t = typename vec3_of<T>::type;  // Vec3 for double, Vec3V for V4

// select(mask, a, b): a where mask, b elsewhere
[[nodiscard, gnu::always_inline]] inline double select(bool m, double a, double b) noexcept { return m ? a : b; }
[[nodiscard, gnu::always_inline]] inline Vec3 select(bool m, const Vec3& a, const Vec3& b) noexcept { return m ? a : b; }
[[nodiscard, gnu::always_inline]] inline V4 select(const M4& m, const V4& a, const V4& b) noexcept { return m ? a : b; }
[[nodiscard, gnu::always_inline]] inline Vec3V select(const M4& m, const Vec3V& a, const Vec3V& b) noexcept {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
[[nodiscard, gnu::always_inline]] inline bool both(bool a, bool b) noexcept { return a && b; }
[[nodiscard, gnu::always_inline]] inline M4 both(const M4& a, const M4& b) noexcept { return a & b; }

// cond ? a() : b(): only the chosen side for a bool; both, selected per lane, for a mask.
template <class Cond, class A, class B>
[[nodiscard, gnu::always_inline]] inline auto choose(const Cond& cond, A&& a, B&& b) noexcept {
  if constexpr (std::is_same_v<Cond, bool>) return cond ? a() : b();
  else return select(cond, a(), b());
}

// if (cond) f(refs...): a branch for a bool; for a mask, f on copies, selected per lane.
template <class Cond, class F, class... R>
[[gnu::always_inline]] inline void apply_if(const Cond& cond, F&& f, R&... refs) noexcept {
  if constexpr (std::is_same_v<Cond, bool>) {
    if (cond) f(refs...);
  } else {
    std::tuple<R...> copy{refs...};
    std::apply(f, copy);
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((refs = select(cond, std::get<I>(copy), refs)), ...);
    }(std::index_sequence_for<R...>{});
  }
}

}  // namespace cgcm::lanes

#pragma GCC diagnostic pop
