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
  auto wrap = [n](double i) {
    const double m = std::fmod(i, static_cast<double>(n));
    int r = static_cast<int>(m < 0.0 ? m + n : m);
    return r >= n ? r - n : r;
  };
  if (kernel == MappingKernel::cic) {
    const double i0 = std::floor(xi);
    const double t = xi - i0;  // [0, 1)
    s.count = 2;
    s.idx = {wrap(i0), wrap(i0 + 1.0), 0};
    s.w = {1.0 - t, t, 0.0};
  } else {
    const double i0 = std::floor(xi + 0.5);
    const double t = xi - i0;  // [-1/2, 1/2)
    s.count = 3;
    s.idx = {wrap(i0 - 1.0), wrap(i0), wrap(i0 + 1.0)};
    s.w = {0.5 * (0.5 - t) * (0.5 - t), 0.75 - t * t, 0.5 * (0.5 + t) * (0.5 + t)};
  }
  return s;
}

// 3-D weights of one particle for one MAC location.
struct Stencil3D {
  std::array<Stencil1D, 3> dir;

  template <class F>  // f(linear node index, weight)
  void for_each(const Grid& g, F&& f) const {
    for (int c = 0; c < dir[2].count; ++c)
      for (int b = 0; b < dir[1].count; ++b) {
        const double wbc = dir[1].w[static_cast<std::size_t>(b)] * dir[2].w[static_cast<std::size_t>(c)];
        for (int a = 0; a < dir[0].count; ++a)
          f(g.index(dir[0].idx[static_cast<std::size_t>(a)], dir[1].idx[static_cast<std::size_t>(b)], dir[2].idx[static_cast<std::size_t>(c)]),
            dir[0].w[static_cast<std::size_t>(a)] * wbc);
      }
  }
  // Interpolated value sum_nodes w f[node].
  [[nodiscard]] double gather(const Grid& g, const std::vector<double>& field) const {
    double s = 0.0;
    for_each(g, [&](std::size_t c, double w) { s += w * field[c]; });
    return s;
  }
  // field[node] += w * value.
  void scatter(const Grid& g, std::vector<double>& field, double value) const {
    for_each(g, [&](std::size_t c, double w) { field[c] += w * value; });
  }
};

[[nodiscard]] inline Stencil3D stencil(const Grid& g, int location, const Vec3d& x, MappingKernel kernel) noexcept {
  Stencil3D s;
  for (int d = 0; d < 3; ++d)
    s.dir[static_cast<std::size_t>(d)] = stencil_1d(x[static_cast<std::size_t>(d)], g.h(), Grid::node_offset(location, d), g.n(d), kernel);
  return s;
}

}  // namespace cgcm::gas
