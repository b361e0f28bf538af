#pragma once
// Lanes of doubles shared by the SIMD kernels (the DEM pair kernel through lanes.hpp, the
// coupling sweeps in solver/coupling/kernel.hpp): V2 / V4 = two / four doubles (GCC / Clang
// vector extensions), unaligned load and store, splat, and CGCM_SIMD_CLONES, which compiles a
// kernel twice on x86-64, for AVX (four lanes per instruction) and for the SSE2 baseline, the
// loader picking one per machine (function multi-versioning; -DCGCM_SIMD_CLONES= builds the
// baseline alone, e.g. to compare it with the AVX clone). Lane-wise vector arithmetic is the
// scalar arithmetic per lane as long as nothing is contracted into FMA: GCC contracts in C++
// even with -std=c++20 wherever FMA is enabled (measured: -mfma changed the pair kernel's
// results), so the clones stay "avx", which has none, and both clones give the same bits.
#include <cstring>
#include <type_traits>

#ifndef CGCM_SIMD_CLONES
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CGCM_SIMD_CLONES __attribute__((target_clones("avx", "default")))
#else
#define CGCM_SIMD_CLONES
#endif
#endif

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // V4 by value between inline functions only

namespace cgcm::simd {

using V2 = double __attribute__((vector_size(16)));
using V4 = double __attribute__((vector_size(32)));

template <class V>
[[nodiscard, gnu::always_inline]] inline V load(const double* p) noexcept {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
[[gnu::always_inline]] inline void store(double* p, const V& v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

// s in every lane (or s itself for T = double), spelled out: the SSE2 baseline otherwise
// builds a V4 times a scalar through the stack (stores of one lane, a load of two: a
// store-forwarding stall per product).
template <class T>
[[nodiscard, gnu::always_inline]] inline T splat(double s) noexcept {
  if constexpr (std::is_same_v<T, V4>) return V4{s, s, s, s};
  else if constexpr (std::is_same_v<T, V2>) return V2{s, s};
  else return s;
}

}  // namespace cgcm::simd

#pragma GCC diagnostic pop
