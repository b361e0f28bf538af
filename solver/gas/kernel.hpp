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
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "solver/gas/grid.hpp"

namespace cgcm::gas {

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

[[nodiscard]] inline Stencil3D stencil(const Grid& g, int location, const Vec3d& x, MappingKernel kernel) noexcept {
  std::array<Stencil1D, 3> s;
  for (int d = 0; d < 3; ++d)
    s[static_cast<std::size_t>(d)] = stencil_1d(x[static_cast<std::size_t>(d)], g.h(), Grid::node_offset(location, d), g.n(d), kernel);
  return Stencil3D(g, s);
}

// The stencils of all four MAC locations (faces x, y, z, cell centre) of one particle, from
// the two distinct 1-D stencils (node offsets 0 and 1/2) per direction.
[[nodiscard]] inline std::array<Stencil3D, 4> stencils_all(const Grid& g, const Vec3d& x, MappingKernel kernel) noexcept {
  std::array<Stencil1D, 3> face, centre;
  for (std::size_t d = 0; d < 3; ++d) {
    const int n = g.n(static_cast<int>(d));
    face[d] = stencil_1d(x[d], g.h(), 0.0, n, kernel);
    centre[d] = stencil_1d(x[d], g.h(), 0.5, n, kernel);
  }
  return {Stencil3D(g, {face[0], centre[1], centre[2]}), Stencil3D(g, {centre[0], face[1], centre[2]}),
          Stencil3D(g, {centre[0], centre[1], face[2]}), Stencil3D(g, centre)};
}

}  // namespace cgcm::gas
