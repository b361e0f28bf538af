#pragma once
// The velocity-Verlet half steps of equal particles (UniformParticles: one mass and moment
// of inertia) over the Vec3 arrays seen as flat runs of doubles, four at a time. With one
// 1/m the kick h (1/m_i) f_i is the same factor c = h/m times every component, so the loops
// are element-wise: each element gets the scalar loop's operations on the same operands in
// the same order, bit for bit System::advance's per-particle loops (CGCM_SIMD_CLONES: no
// FMA contraction in either clone). In the dilute and small coupled states of the quick
// profile the per-particle loops were a third of the run (perf), scalar SSE2 code.
#include <algorithm>
#include <cstddef>

#include "solver/math/simd.hpp"
#include "solver/math/vec3.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // V4 by value inside these functions only

namespace cgcm::dem::verlet {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the kicks view Vec3 arrays as runs of doubles");

// The body force of elements k .. k + 3 for k = 0, 4, 8 (mod 12): over the Vec3 arrays the
// pattern x y z repeats every 12 doubles (three V4).
struct BodyLanes {
  simd::V4 b0, b1, b2;
};
[[gnu::always_inline]] inline BodyLanes body_lanes(Vec3 body) noexcept {
  BodyLanes b;
  b.b0 = simd::V4{body.x, body.y, body.z, body.x};
  b.b1 = simd::V4{body.y, body.z, body.x, body.y};
  b.b2 = simd::V4{body.z, body.x, body.y, body.z};
  return b;
}
// The largest |v|^2 of n particles (norm2, as the scalar loop forms it: (vx vx + vy vy) + vz vz).
[[gnu::always_inline]] inline double largest_norm2(const Vec3* vv, std::size_t n) noexcept {
  double max_v2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) max_v2 = std::max(max_v2, norm2(vv[i]));
  return max_v2;
}

// n particles: v += c f, x += dt v, then f = ext + body (the new force sum starts at the
// external and body forces, body = m g). Returns the largest |v|^2 (norm2, as the scalar
// loop forms it: (vx vx + vy vy) + vz vz).
CGCM_SIMD_CLONES inline double kick_drift(Vec3* vv, Vec3* xx, Vec3* ff, const Vec3* ee, std::size_t n, double c,
                                          double dt, Vec3 body) {
  using simd::V4;
  double* __restrict v = &vv->x;
  double* __restrict x = &xx->x;
  double* __restrict f = &ff->x;
  const double* __restrict e = &ee->x;
  const std::size_t m = 3 * n;
  const V4 cc = simd::splat<V4>(c), dd = simd::splat<V4>(dt);
  const auto [b0, b1, b2] = body_lanes(body);
  std::size_t k = 0;
  const auto four = [&](std::size_t o, V4 b) __attribute__((always_inline)) {
    const V4 vn = simd::load<V4>(v + o) + cc * simd::load<V4>(f + o);
    simd::store(v + o, vn);
    simd::store(x + o, simd::load<V4>(x + o) + dd * vn);
    simd::store(f + o, simd::load<V4>(e + o) + b);
  };
  for (; k + 12 <= m; k += 12) {
    four(k, b0);
    four(k + 4, b1);
    four(k + 8, b2);
  }
  for (; k < m; ++k) {
    v[k] += c * f[k];
    x[k] += dt * v[k];
    f[k] = e[k] + body[static_cast<int>(k % 3)];
  }
  return largest_norm2(vv, n);
}

// n particles: a += c b, then b = 0 (the spins' first half kick, the torque sum restarted).
CGCM_SIMD_CLONES inline void kick_reset(Vec3* aa, Vec3* bb, std::size_t n, double c) {
  using simd::V4;
  double* __restrict a = &aa->x;
  double* __restrict b = &bb->x;
  const std::size_t m = 3 * n;
  const V4 cc = simd::splat<V4>(c), zero = simd::splat<V4>(0.0);
  std::size_t k = 0;
  for (; k + 4 <= m; k += 4) {
    simd::store(a + k, simd::load<V4>(a + k) + cc * simd::load<V4>(b + k));
    simd::store(b + k, zero);
  }
  for (; k < m; ++k) {
    a[k] += c * b[k];
    b[k] = 0.0;
  }
}

// n particles: a += c b (the second half kick). Returns a sum of every new a and of every
// element of also (null: none) that is finite iff all of them are (its order is not the
// scalar loop's: it only tells finite from not).
CGCM_SIMD_CLONES inline double kick_sum(Vec3* aa, const Vec3* bb, const Vec3* also_, std::size_t n, double c) {
  using simd::V4;
  double* __restrict a = &aa->x;
  const double* __restrict b = &bb->x;
  const std::size_t m = 3 * n;
  const V4 cc = simd::splat<V4>(c);
  V4 acc = simd::splat<V4>(0.0);
  std::size_t k = 0;
  for (; k + 4 <= m; k += 4) {
    const V4 an = simd::load<V4>(a + k) + cc * simd::load<V4>(b + k);
    simd::store(a + k, an);
    acc += an;
  }
  double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (; k < m; ++k) {
    a[k] += c * b[k];
    sum += a[k];
  }
  if (also_ != nullptr) {
    const double* __restrict s = &also_->x;
    V4 acc2 = simd::splat<V4>(0.0);
    std::size_t j = 0;
    for (; j + 4 <= m; j += 4) acc2 += simd::load<V4>(s + j);
    sum += (acc2[0] + acc2[1]) + (acc2[2] + acc2[3]);
    for (; j < m; ++j) sum += s[j];
  }
  return sum;
}

// The end of one step and the start of the next in one pass (System::run): per element
// kick_sum's a += c f, then kick_drift's v += c f, x += dt v, f = ext + body, on the same
// operands in the same order, so bit for bit the two calls; one sweep over v, x, f instead of
// two (at N ~ 1e5 the arrays come from memory). Returns kick_sum's finite-iff sum (of the
// first kick's v and the x before the drift) and kick_drift's largest |v|^2.
struct KickKick {
  double sum = 0.0, max_v2 = 0.0;
};
CGCM_SIMD_CLONES inline KickKick kick_kick_drift(Vec3* vv, Vec3* xx, Vec3* ff, const Vec3* ee, std::size_t n, double c,
                                                 double dt, Vec3 body) {
  using simd::V4;
  double* __restrict v = &vv->x;
  double* __restrict x = &xx->x;
  double* __restrict f = &ff->x;
  const double* __restrict e = &ee->x;
  const std::size_t m = 3 * n;
  const V4 cc = simd::splat<V4>(c), dd = simd::splat<V4>(dt);
  const auto [b0, b1, b2] = body_lanes(body);
  V4 acc = simd::splat<V4>(0.0);
  std::size_t k = 0;
  const auto four = [&](std::size_t o, V4 b) __attribute__((always_inline)) {
    const V4 fo = simd::load<V4>(f + o), xo = simd::load<V4>(x + o);
    const V4 v1 = simd::load<V4>(v + o) + cc * fo;  // the second kick of the step ending
    acc += v1 + xo;
    const V4 v2 = v1 + cc * fo;  // the first kick of the next
    simd::store(v + o, v2);
    simd::store(x + o, xo + dd * v2);
    simd::store(f + o, simd::load<V4>(e + o) + b);
  };
  for (; k + 12 <= m; k += 12) {
    four(k, b0);
    four(k + 4, b1);
    four(k + 8, b2);
  }
  double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (; k < m; ++k) {
    v[k] += c * f[k];
    sum += v[k] + x[k];
    v[k] += c * f[k];
    x[k] += dt * v[k];
    f[k] = e[k] + body[static_cast<int>(k % 3)];
  }
  return {sum, largest_norm2(vv, n)};
}

// The spins' part of the same: kick_sum's a += c b, then kick_reset's a += c b, b = 0.
// Returns the finite-iff sum of the first kick's values.
CGCM_SIMD_CLONES inline double kick_kick_reset(Vec3* aa, Vec3* bb, std::size_t n, double c) {
  using simd::V4;
  double* __restrict a = &aa->x;
  double* __restrict b = &bb->x;
  const std::size_t m = 3 * n;
  const V4 cc = simd::splat<V4>(c), zero = simd::splat<V4>(0.0);
  V4 acc = zero;
  std::size_t k = 0;
  for (; k + 4 <= m; k += 4) {
    const V4 bo = simd::load<V4>(b + k);
    const V4 a1 = simd::load<V4>(a + k) + cc * bo;
    acc += a1;
    simd::store(a + k, a1 + cc * bo);
    simd::store(b + k, zero);
  }
  double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (; k < m; ++k) {
    a[k] += c * b[k];
    sum += a[k];
    a[k] += c * b[k];
    b[k] = 0.0;
  }
  return sum;
}

}  // namespace cgcm::dem::verlet

#pragma GCC diagnostic pop
