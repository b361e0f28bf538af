#include "figures/analysis/mapping_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cgcm::analysis {

namespace {

double wrap(double x, double L) noexcept {
  double y = std::fmod(x, L);
  if (y < 0.0) y += L;
  if (y >= L) y -= L;  // fmod(-tiny) + L rounds to L
  return y;
}

std::size_t wrap_index(long i, std::size_t n) noexcept {
  const long nn = static_cast<long>(n);
  long r = i % nn;
  if (r < 0) r += nn;
  return static_cast<std::size_t>(r);
}

}  // namespace

MappingMesh::MappingMesh(Vec3 box, double cell_size) : box_(box) {
  if (!(cell_size > 0.0) || !(box.x > 0.0) || !(box.y > 0.0) || !(box.z > 0.0)) {
    throw std::invalid_argument("MappingMesh: box lengths and cell size must be positive");
  }
  for (int a = 0; a < 3; ++a) {
    const double cells = std::round(box[a] / cell_size);
    n_[static_cast<std::size_t>(a)] = static_cast<std::size_t>(std::max(3.0, cells));
    h_[static_cast<std::size_t>(a)] = box[a] / static_cast<double>(n_[static_cast<std::size_t>(a)]);
  }
}

std::size_t MappingMesh::neighbour(std::size_t cell, int axis, long offset) const noexcept {
  auto c = ijk(cell);
  const auto a = static_cast<std::size_t>(axis);
  c[a] = wrap_index(static_cast<long>(c[a]) + offset, n_[a]);
  return index(c[0], c[1], c[2]);
}

std::size_t MappingMesh::cell_of(Vec3 x) const noexcept {
  std::array<std::size_t, 3> c{};
  for (std::size_t a = 0; a < 3; ++a) {
    const double y = wrap(x[static_cast<int>(a)], box_[static_cast<int>(a)]);
    c[a] = std::min(n_[a] - 1, static_cast<std::size_t>(y / h_[a]));
  }
  return index(c[0], c[1], c[2]);
}

Vec3 MappingMesh::cell_centre(std::size_t cell) const noexcept {
  const auto c = ijk(cell);
  return {(static_cast<double>(c[0]) + 0.5) * h_[0], (static_cast<double>(c[1]) + 0.5) * h_[1],
          (static_cast<double>(c[2]) + 0.5) * h_[2]};
}

Stencil MappingMesh::trilinear(Vec3 x) const noexcept {
  // Cell centres sit at (i + 1/2) h: s = y/h - 1/2 has integer part i0 (lower centre) and
  // fractional part t; periodic wrap of i0 and i0 + 1.
  std::array<std::size_t, 3> lo{}, hi{};
  std::array<double, 3> t{};
  for (std::size_t a = 0; a < 3; ++a) {
    const double y = wrap(x[static_cast<int>(a)], box_[static_cast<int>(a)]);
    const double s = y / h_[a] - 0.5;
    const double f = std::floor(s);
    t[a] = s - f;
    lo[a] = wrap_index(static_cast<long>(f), n_[a]);
    hi[a] = wrap_index(static_cast<long>(f) + 1, n_[a]);
  }
  Stencil st;
  int m = 0;
  for (int dk = 0; dk < 2; ++dk) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int di = 0; di < 2; ++di) {
        const auto um = static_cast<std::size_t>(m);
        st.cell[um] = index(di ? hi[0] : lo[0], dj ? hi[1] : lo[1], dk ? hi[2] : lo[2]);
        st.weight[um] = (di ? t[0] : 1.0 - t[0]) * (dj ? t[1] : 1.0 - t[1]) * (dk ? t[2] : 1.0 - t[2]);
        ++m;
      }
    }
  }
  return st;
}

io::CellGrid MappingMesh::grid() const noexcept {
  io::CellGrid g;
  g.n = n_;
  g.origin = {0.0, 0.0, 0.0};
  g.spacing = h_;
  return g;
}

void particle_weights(const MappingMesh& mesh, Mapping mapping, Vec3 x, double r, std::vector<CellWeight>& out) {
  out.clear();
  if (mapping == Mapping::centre) {
    out.push_back({mesh.cell_of(x), 1.0});
    return;
  }
  // divided: 2 equal-volume shells (volume fractions [0, 1/2] and [1/2, 1]); each part sits
  // at the radius enclosing the middle of its shell's volume, r_k = r ((k + 1/2) / 2)^(1/3),
  // along 14 directions (6 axes, 8 cube diagonals): 28 parts of volume V_p / 28 whose
  // centroid is the particle centre.
  static const double inv3 = 1.0 / std::sqrt(3.0);
  static const std::array<Vec3, 14> dirs{{{1, 0, 0},
                                          {-1, 0, 0},
                                          {0, 1, 0},
                                          {0, -1, 0},
                                          {0, 0, 1},
                                          {0, 0, -1},
                                          {inv3, inv3, inv3},
                                          {inv3, inv3, -inv3},
                                          {inv3, -inv3, inv3},
                                          {inv3, -inv3, -inv3},
                                          {-inv3, inv3, inv3},
                                          {-inv3, inv3, -inv3},
                                          {-inv3, -inv3, inv3},
                                          {-inv3, -inv3, -inv3}}};
  const std::array<double, 2> radii{r * std::cbrt(0.25), r * std::cbrt(0.75)};
  constexpr double w = 1.0 / 28.0;
  for (double rk : radii) {
    for (const Vec3& e : dirs) {
      const std::size_t c = mesh.cell_of(x + rk * e);
      auto it = std::find_if(out.begin(), out.end(), [c](const CellWeight& cw) { return cw.cell == c; });
      if (it == out.end()) {
        out.push_back({c, w});
      } else {
        it->weight += w;
      }
    }
  }
}

}  // namespace cgcm::analysis
