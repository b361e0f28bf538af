#pragma once
// Particle <-> grid weights (the "mapping kernel").
//
// Both kernels are tensor products of 1-D B-splines on the node lattice of one MAC
// location (cell centres or one family of faces, grid.hpp). Their 1-D weights sum to
// 1 exactly for any position (partition of unity), so
//     sum over nodes of the mapped quantity = sum over particles        (conservative)
// and the same weights serve particle -> grid (scatter) and grid -> particle
// (interpolation): the interpolation is the transpose of the mapping, which is what
// makes the gas sink and the particle force sum to exactly zero (coupling.hpp).
//   cic: linear B-spline ("divided volume"/cloud-in-cell), 2 nodes per direction, C0.
//   tsc: quadratic B-spline (triangular-shaped cloud), 3 nodes per direction, C1 in
//        the particle position (smooth in space and time); the default.
// Node indices are wrapped periodically, so a particle near or beyond a periodic face
// (any position, not only [0, L)) deposits onto the nodes across it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "solver/gas/cell_layout.hpp"
#include "solver/gas/distribution.hpp"
#include "solver/gas/grid.hpp"
#include "solver/math/simd.hpp"

namespace cgcm::coupling {

using gas::Grid;
using gas::kCellCentre, gas::kFaceX, gas::kFaceY, gas::kFaceZ;

enum class MappingKernel { cic, tsc };

[[nodiscard]] constexpr std::string_view to_string(MappingKernel k) noexcept { return k == MappingKernel::cic ? "cic" : "tsc"; }
[[nodiscard]] inline std::optional<MappingKernel> parse_mapping_kernel(std::string_view s) noexcept {
  if (s == "cic" || s == "divided_volume") return MappingKernel::cic;
  if (s == "tsc") return MappingKernel::tsc;
  return std::nullopt;
}

struct Stencil1D {
  std::array<int, 3> idx{};   // wrapped node indices
  std::array<double, 3> w{};  // weights, sum 1
  int count = 0;
};

// 1-D weights of position x [m] on nodes at (i + offset) h, i = 0..n-1, periodic.
[[nodiscard]] inline Stencil1D stencil_1d(double x, double h, double offset, int n, MappingKernel kernel) noexcept {
  Stencil1D s;
  const double xi = x / h - offset;  // position in node units
  // one integer modulo per call; the neighbours wrap by +-n
  auto base = [n](double f) {
    const auto i = static_cast<long>(f);
    if (i >= 0 && i < n) return static_cast<int>(i);  // inside the box: no division
    const long r = i % n;
    return static_cast<int>(r < 0 ? r + n : r);
  };
  auto up = [n](int i) { return i + 1 == n ? 0 : i + 1; };
  if (kernel == MappingKernel::cic) {
    const double f = std::floor(xi);
    const double t = xi - f;  // [0, 1)
    const int i0 = base(f);
    s.count = 2;
    s.idx = {i0, up(i0), 0};
    s.w = {1.0 - t, t, 0.0};
  } else {
    const double f = std::floor(xi + 0.5);
    const double t = xi - f;  // [-1/2, 1/2)
    const int i0 = base(f);
    s.count = 3;
    s.idx = {i0 == 0 ? n - 1 : i0 - 1, i0, up(i0)};
    s.w = {0.5 * (0.5 - t) * (0.5 - t), 0.75 - t * t, 0.5 * (0.5 + t) * (0.5 + t)};
  }
  return s;
}

// 3-D weights of one particle for one MAC location: the tensor product of three 1-D
// stencils, applied by loops unrolled for the kernel's node count (2 or 3 per direction).
struct Stencil3D {
  std::array<Stencil1D, 3> dir{};
  std::size_t nx = 0, nxy = 0;

  Stencil3D() = default;
  Stencil3D(const Grid& g, const std::array<Stencil1D, 3>& s)
      : dir(s), nx(static_cast<std::size_t>(g.n(0))), nxy(static_cast<std::size_t>(g.n(0)) * static_cast<std::size_t>(g.n(1))) {}

  template <class F>  // f(linear node index, weight)
  void for_each(F&& f) const {
    if (dir[0].count == 3) apply<3>(f);
    else apply<2>(f);
  }
  // Interpolated value sum_nodes w f[node].
  [[nodiscard]] double gather(const std::vector<double>& field) const {
    double s = 0.0;
    for_each([&](std::size_t c, double w) { s += w * field[c]; });
    return s;
  }
  // field[node] += w * value.
  void scatter(std::vector<double>& field, double value) const {
    for_each([&](std::size_t c, double w) { field[c] += w * value; });
  }

 private:
  template <int N, class F>
  void apply(F& f) const {
    for (std::size_t c = 0; c < N; ++c) {
      const std::size_t zc = nxy * static_cast<std::size_t>(dir[2].idx[c]);
      for (std::size_t b = 0; b < N; ++b) {
        const double wbc = dir[1].w[b] * dir[2].w[c];
        const std::size_t base = zc + nx * static_cast<std::size_t>(dir[1].idx[b]);
        for (std::size_t a = 0; a < N; ++a) f(base + static_cast<std::size_t>(dir[0].idx[a]), dir[0].w[a] * wbc);
      }
    }
  }
};

[[nodiscard]] inline Stencil3D stencil(const Grid& g, int location, const Vec3& x, MappingKernel kernel) noexcept {
  std::array<Stencil1D, 3> s;
  for (int d = 0; d < 3; ++d)
    s[static_cast<std::size_t>(d)] = stencil_1d(x[static_cast<std::size_t>(d)], g.h(), Grid::node_offset(location, d), g.n(d), kernel);
  return Stencil3D(g, s);
}

// The stencils of all four MAC locations (faces x, y, z, cell centre) of one particle, from
// the two distinct 1-D stencils (node offsets 0 and 1/2) per direction.
[[nodiscard]] inline std::array<Stencil3D, 4> stencils_all(const Grid& g, const Vec3& x, MappingKernel kernel) noexcept {
  std::array<Stencil1D, 3> face, centre;
  for (std::size_t d = 0; d < 3; ++d) {
    const int n = g.n(static_cast<int>(d));
    face[d] = stencil_1d(x[d], g.h(), 0.0, n, kernel);
    centre[d] = stencil_1d(x[d], g.h(), 0.5, n, kernel);
  }
  return {Stencil3D(g, {face[0], centre[1], centre[2]}), Stencil3D(g, {centre[0], face[1], centre[2]}),
          Stencil3D(g, {centre[0], centre[1], face[2]}), Stencil3D(g, centre)};
}

// ---- one weight evaluation per particle, shared by mapping and interpolation (issue 14) ----
//
// The coupling sweeps work on PADDED copies of the node lattice of each MAC location, so that
// a particle's N nodes per direction (N = 3 tsc, 2 cic) are consecutive, p0 .. p0 + N - 1, with
// no wrap: the whole N^3 stencil is one base index plus compile-time row offsets.
//   whole grid: one ghost layer on each side, (nx + 2)(ny + 2)(nz + 2) nodes, padded node
//     p = 0..n+1 standing for the periodic node (p - 1) mod n; particles wrap into the box.
//     Scattered fields are folded back onto the periodic lattice (interior + ghost partial
//     sums, a different summation order than a direct periodic scatter, so equal to it to
//     round-off), gathered fields are copied out with their ghosts first.
//   block (domain decomposition, gas/distribution.hpp): the process's block of nodes with
//     kBlockLayers ghost layers on each side, padded node p standing for global node
//     lo + p - kBlockLayers, no wrap. Two layers reach every node of an owned particle: it
//     may lie up to half the DEM skin outside its block between rebuilds (much less than half
//     a cell), which moves its first node by at most one. Fold is the halo's reverse sum
//     (SumBoundary), fill its forward copy (FillBoundary); fields outside are in the
//     gas::CellLayout of the block.
inline constexpr std::size_t kPaddedTail = 4;  // doubles after a padded lattice that a row of 4 lanes may touch
inline constexpr int kBlockLayers = 2;

class PaddedLayout {
 public:
  explicit PaddedLayout(const Grid& g)
      : n_(g.dims()), px_(static_cast<std::size_t>(n_[0]) + 2), sy_(px_), sz_(px_ * (static_cast<std::size_t>(n_[1]) + 2)),
        size_(sz_ * (static_cast<std::size_t>(n_[2]) + 2)) {
    for (std::size_t d = 0; d < 3; ++d) {
      const int n = n_[d];
      wrap_[d].resize(static_cast<std::size_t>(n) + 2);
      for (int p = 0; p < n + 2; ++p) wrap_[d][static_cast<std::size_t>(p)] = static_cast<std::size_t>((p - 1 + n) % n);
    }
  }
  // The block of `cells` (a block CellLayout) padded by kBlockLayers, folded and filled by
  // `halo` (a Distribution's lattice_halo(kBlockLayers), which must outlive this layout).
  PaddedLayout(const gas::CellLayout& cells, gas::LatticeHalo* halo)
      : n_(cells.cells()), px_(static_cast<std::size_t>(n_[0] + 2 * kBlockLayers)), sy_(px_),
        sz_(px_ * static_cast<std::size_t>(n_[1] + 2 * kBlockLayers)), size_(sz_ * static_cast<std::size_t>(n_[2] + 2 * kBlockLayers)),
        cells_(&cells), halo_(halo) {
    for (std::size_t d = 0; d < 3; ++d) origin_[d] = cells.first_cell()[d] - kBlockLayers;
  }
  [[nodiscard]] bool is_block() const noexcept { return halo_ != nullptr; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t sy() const noexcept { return sy_; }
  [[nodiscard]] std::size_t sz() const noexcept { return sz_; }
  [[nodiscard]] std::array<std::size_t, 3> strides() const noexcept { return {1, sy_, sz_}; }
  // Padded nodes along d.
  [[nodiscard]] long extent(std::size_t d) const noexcept { return static_cast<long>(d == 0 ? px_ : d == 1 ? sz_ / sy_ : size_ / sz_); }
  // Block: the padded index along d of global node `node` (may lie outside [0, extent)).
  [[nodiscard]] long block_node(std::size_t d, long node) const noexcept { return node - origin_[d]; }

  // out[k][c] = the sum of the padded values standing for cell c; K fields interleaved per node
  // (padded[K p + k] -> out[k][c]). Block: c in the CellLayout, owned cells set, ghosts 0, and
  // `padded` itself is left summed into its owned nodes.
  template <std::size_t K>
  void fold(std::vector<double>& padded, const std::array<double*, K>& out) const {
    if (halo_ != nullptr) {
      halo_->sum_into_owners(std::span<double>(padded.data(), K * size_), static_cast<int>(K));
      for (double* o : out) std::fill(o, o + cells_->size(), 0.0);
      for_each_owned([&](std::size_t p, std::size_t c) {
        for (std::size_t k = 0; k < K; ++k) out[k][c] = padded[K * p + k];
      });
      return;
    }
    const std::size_t nc = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
    for (double* o : out) std::fill(o, o + nc, 0.0);
    for_each_node([&](std::size_t p, std::size_t c) {
      for (std::size_t k = 0; k < K; ++k) out[k][c] += padded[K * p + k];
    });
  }
  // padded[K p + k] = in[k][c] for every padded node p standing for c (ghosts included; a
  // block takes its ghosts from the neighbours, a collective call).
  template <std::size_t K>
  void fill(const std::array<const double*, K>& in, std::vector<double>& padded) const {
    padded.resize(K * size_ + kPaddedTail);
    if (halo_ != nullptr) {
      for_each_owned([&](std::size_t p, std::size_t c) {
        for (std::size_t k = 0; k < K; ++k) padded[K * p + k] = in[k][c];
      });
      halo_->fill_ghosts(std::span<double>(padded.data(), K * size_), static_cast<int>(K));
    } else {
      for_each_node([&](std::size_t p, std::size_t c) {
        for (std::size_t k = 0; k < K; ++k) padded[K * p + k] = in[k][c];
      });
    }
    std::fill(padded.end() - kPaddedTail, padded.end(), 0.0);
  }

 private:
  template <class F>
  void for_each_node(F&& f) const {
    const std::size_t nx = static_cast<std::size_t>(n_[0]), nxy = nx * static_cast<std::size_t>(n_[1]);
    std::size_t p = 0;
    for (std::size_t k = 0; k < wrap_[2].size(); ++k)
      for (std::size_t j = 0; j < wrap_[1].size(); ++j) {
        const std::size_t row = nxy * wrap_[2][k] + nx * wrap_[1][j];
        for (std::size_t i = 0; i < px_; ++i, ++p) f(p, row + wrap_[0][i]);
      }
  }
  // f(padded index, CellLayout index) for the block's owned cells
  template <class F>
  void for_each_owned(F&& f) const {
    const std::size_t L = kBlockLayers;
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j) {
        const std::size_t p0 = L + sy_ * (L + static_cast<std::size_t>(j)) + sz_ * (L + static_cast<std::size_t>(k));
        const std::size_t c0 = cells_->index(0, j, k);
        for (int i = 0; i < n_[0]; ++i) f(p0 + static_cast<std::size_t>(i), c0 + static_cast<std::size_t>(i));
      }
  }

  std::array<int, 3> n_;
  std::size_t px_, sy_, sz_, size_;
  std::array<std::vector<std::size_t>, 3> wrap_;
  const gas::CellLayout* cells_ = nullptr;
  gas::LatticeHalo* halo_ = nullptr;
  std::array<long, 3> origin_{};
};

// A particle's weights: the 1-D weights on both node lattices of each direction (offset 0, the
// d-faces; offset 1/2, the cell centres), bit for bit stencil_1d's (same floor, same formulas),
// and for each MAC location l (faces x, y, z, cell centre; l uses the face lattice along l, the
// centre lattice along the other two, as stencils_all) the padded index of its first node.
struct ParticleStencil {
  std::array<std::array<double, 3>, 3> face, centre;  // [d][node]
  std::array<std::uint32_t, 4> base;                 // padded index of node (0, 0, 0), per location
  [[nodiscard]] const std::array<double, 3>& w(int location, int d) const noexcept {
    const auto k = static_cast<std::size_t>(d);
    return location == d ? face[k] : centre[k];
  }
};

namespace detail {
// floor(y) for |y| < 2^63, equal to std::floor (no libm call without SSE4.1).
[[nodiscard]] inline long floor_long(double y) noexcept {
  const auto i = static_cast<long>(y);
  return static_cast<double>(i) > y ? i - 1 : i;
}
[[nodiscard]] inline std::size_t wrap(long i, long n) noexcept {
  if (i >= 0 && i < n) return static_cast<std::size_t>(i);
  const long r = i % n;
  return static_cast<std::size_t>(r < 0 ? r + n : r);
}
// stencil_1d(x, h, offset, n, kernel)'s weights for xi = x / h - offset; returns the global
// index of the first node (tsc: i0 - 1, cic: i0), not wrapped.
inline long fill_axis(std::array<double, 3>& w, double xi, MappingKernel kernel) noexcept {
  if (kernel == MappingKernel::tsc) {
    const long f = floor_long(xi + 0.5);
    const double t = xi - static_cast<double>(f);  // [-1/2, 1/2)
    w = {0.5 * (0.5 - t) * (0.5 - t), 0.75 - t * t, 0.5 * (0.5 + t) * (0.5 + t)};
    return f - 1;
  }
  const long f = floor_long(xi);
  const double t = xi - static_cast<double>(f);  // [0, 1)
  w = {1.0 - t, t, 0.0};
  return f;
}
}  // namespace detail

// What particle_stencil reads of the grid and the padded layout, copied once per sweep into a
// local (the stencil's stores could otherwise alias them and force a reload per particle).
struct StencilFrame {
  double h = 1.0;
  std::array<long, 3> n{}, origin{}, extent{};  // cells; block: padded origin and extent
  std::array<std::size_t, 3> stride{};
  bool block = false;
  StencilFrame(const Grid& g, const PaddedLayout& pad) noexcept : h(g.h()), stride(pad.strides()), block(pad.is_block()) {
    for (std::size_t d = 0; d < 3; ++d) {
      n[d] = g.n(static_cast<int>(d));
      origin[d] = -pad.block_node(d, 0);
      extent[d] = pad.extent(d);
    }
  }
};

// The particle's weights and first padded nodes, for the kernel with N nodes per direction
// (3 tsc, 2 cic) on the whole grid (Block false) or a block. Returns false (a block only) when
// a node lies outside the padded block: the particle is farther from its block than the
// layout reaches.
template <int N, bool Block>
inline bool particle_stencil(ParticleStencil& out, const StencilFrame& fr, const Vec3& x) noexcept {
  constexpr MappingKernel kernel = N == 3 ? MappingKernel::tsc : MappingKernel::cic;
  constexpr long last = N - 1;
  ParticleStencil p;
  std::array<std::size_t, 3> face{}, centre{};
  bool inside = true;
#pragma GCC unroll 3
  for (std::size_t d = 0; d < 3; ++d) {
    const long n = fr.n[d];
    const double xi = x[d] / fr.h;
    const long f0 = detail::fill_axis(p.face[d], xi, kernel), c0 = detail::fill_axis(p.centre[d], xi - 0.5, kernel);
    if constexpr (Block) {
      const long fp = f0 - fr.origin[d], cp = c0 - fr.origin[d], e = fr.extent[d];
      inside = inside && fp >= 0 && cp >= 0 && fp + last < e && cp + last < e;
      face[d] = fr.stride[d] * static_cast<std::size_t>(std::max(fp, 0L));
      centre[d] = fr.stride[d] * static_cast<std::size_t>(std::max(cp, 0L));
    } else {  // padded index of the first node: node i -> padded (i mod n) + 1, tsc's node i0 - 1 -> i0 mod n
      face[d] = fr.stride[d] * (N == 3 ? detail::wrap(f0 + 1, n) : detail::wrap(f0, n) + 1);
      centre[d] = fr.stride[d] * (N == 3 ? detail::wrap(c0 + 1, n) : detail::wrap(c0, n) + 1);
    }
  }
  p.base = {static_cast<std::uint32_t>(face[0] + centre[1] + centre[2]), static_cast<std::uint32_t>(centre[0] + face[1] + centre[2]),
            static_cast<std::uint32_t>(centre[0] + centre[1] + face[2]), static_cast<std::uint32_t>(centre[0] + centre[1] + centre[2])};
  out = p;
  return inside;
}
// Scatter and gather on the N^3 padded nodes from f (the stencil's first node), rows sy, sz
// apart (N = 3 tsc, 2 cic), in the separable form of the tensor product
//   scatter: f[a, b, c] += ((w_x[a] q) w_y[b]) w_z[c]
//   gather:  sum_a w_x[a] sum_c w_z[c] sum_b w_y[b] f[a, b, c]
// one multiplication per node, the x lanes (w_x q) w_y[b] of a scatter formed once per y row
// and every weight broadcast once per call, where the form w_x (w_y w_z) needs one broadcast
// and one scalar product per row (summed in a different order than Stencil3D, so equal to it
// to round-off). Lane-wise on a whole row (V4: tsc's three nodes and a fourth of weight 0,
// which adds +0.0 to the next node and is left out of every gather; V2 for cic), or, in the
// *_pair forms, on two fields interleaved per node (f[2 node], f[2 node + 1]) with the same
// weights. Lane-wise vector arithmetic is the scalar arithmetic per lane (solver/math/simd.hpp),
// so the results do not depend on the instruction set the sweeps are compiled for
// (CGCM_SIMD_CLONES). The weights are passed by value: stores into double fields could
// otherwise alias them.
using W3 = std::array<double, 3>;
using simd::splat;
using simd::V2;
using simd::V4;

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // V4 by value between inline functions only
namespace detail {
using simd::load;
using simd::store;
}  // namespace detail

// One row of N nodes as lanes: V4 (three nodes and a fourth) for tsc, V2 for cic.
template <int N>
using Row = std::conditional_t<N == 3, V4, V2>;

// f[a, b, c] += ((w_x[a] q) w_y[b]) w_z[c] over the N^3 nodes.
template <int N>
inline void scatter1(double* __restrict f, std::size_t sy, std::size_t sz, W3 wx, W3 wy, W3 wz, double q) noexcept {
  using detail::load, detail::store;
  Row<N> x;
  if constexpr (N == 3) x = V4{wx[0], wx[1], wx[2], 0.0} * splat<V4>(q);
  else x = V2{wx[0], wx[1]} * splat<V2>(q);
  std::array<Row<N>, N> xy;
#pragma GCC unroll 3
  for (std::size_t b = 0; b < N; ++b) xy[b] = x * splat<Row<N>>(wy[b]);
#pragma GCC unroll 3
  for (std::size_t c = 0; c < N; ++c)
#pragma GCC unroll 3
    for (std::size_t b = 0; b < N; ++b) {
      double* row = f + c * sz + b * sy;
      store(row, load<Row<N>>(row) + xy[b] * splat<Row<N>>(wz[c]));
    }
}

// (f[2 node], f[2 node + 1]) += ((w_x[a] (qa, qb)) w_y[b]) w_z[c] over the N^3 nodes.
template <int N>
inline void scatter_pair(double* __restrict f, std::size_t sy, std::size_t sz, W3 wx, W3 wy, W3 wz, double qa, double qb) noexcept {
  using detail::load, detail::store;
  const V4 x01 = V4{qa, qb, qa, qb} * V4{wx[0], wx[0], wx[1], wx[1]};  // nodes 0 and 1
  const V2 x2 = V2{qa, qb} * splat<V2>(wx[N - 1]);                                // node 2 (tsc)
  std::array<V4, N> xy01;
  std::array<V2, N> xy2;
#pragma GCC unroll 3
  for (std::size_t b = 0; b < N; ++b) {
    xy01[b] = x01 * splat<V4>(wy[b]);
    xy2[b] = x2 * splat<V2>(wy[b]);
  }
#pragma GCC unroll 3
  for (std::size_t c = 0; c < N; ++c)
#pragma GCC unroll 3
    for (std::size_t b = 0; b < N; ++b) {
      double* row = f + 2 * (c * sz + b * sy);
      store(row, load<V4>(row) + xy01[b] * splat<V4>(wz[c]));
      if constexpr (N == 3) store(row + 4, load<V2>(row + 4) + xy2[b] * splat<V2>(wz[c]));
    }
}

// sum_a w_x[a] sum_c w_z[c] sum_b w_y[b] f[a, b, c].
template <int N>
[[nodiscard]] inline double gather1(const double* f, std::size_t sy, std::size_t sz, W3 wx, W3 wy, W3 wz) noexcept {
  using detail::load;
  Row<N> s{};
#pragma GCC unroll 3
  for (std::size_t c = 0; c < N; ++c) {
    Row<N> t = load<Row<N>>(f + c * sz) * splat<Row<N>>(wy[0]);
#pragma GCC unroll 3
    for (std::size_t b = 1; b < N; ++b) t += load<Row<N>>(f + c * sz + b * sy) * splat<Row<N>>(wy[b]);
    s = c == 0 ? t * splat<Row<N>>(wz[0]) : s + t * splat<Row<N>>(wz[c]);
  }
  if constexpr (N == 3) return wx[0] * s[0] + wx[1] * s[1] + wx[2] * s[2];
  else return wx[0] * s[0] + wx[1] * s[1];
}

// The pair (sum w f[2 node], sum w f[2 node + 1]) in gather1's order.
template <int N>
[[nodiscard]] inline std::array<double, 2> gather_pair(const double* f, std::size_t sy, std::size_t sz, W3 wx, W3 wy, W3 wz) noexcept {
  using detail::load;
  V4 s01{};  // nodes 0 and 1, both fields
  V2 s2{};   // node 2
#pragma GCC unroll 3
  for (std::size_t c = 0; c < N; ++c) {
    const double* row = f + 2 * c * sz;
    V4 t01 = load<V4>(row) * splat<V4>(wy[0]);
    V2 t2{};
    if constexpr (N == 3) t2 = load<V2>(row + 4) * wy[0];
#pragma GCC unroll 3
    for (std::size_t b = 1; b < N; ++b) {
      row = f + 2 * (c * sz + b * sy);
      t01 += load<V4>(row) * splat<V4>(wy[b]);
      if constexpr (N == 3) t2 += load<V2>(row + 4) * wy[b];
    }
    s01 = c == 0 ? t01 * splat<V4>(wz[0]) : s01 + t01 * splat<V4>(wz[c]);
    if constexpr (N == 3) s2 = c == 0 ? t2 * wz[0] : s2 + t2 * wz[c];
  }
  V2 r = V2{s01[0], s01[1]} * wx[0] + V2{s01[2], s01[3]} * wx[1];
  if constexpr (N == 3) r += s2 * wx[2];
  return {r[0], r[1]};
}
#pragma GCC diagnostic pop

}  // namespace cgcm::coupling
