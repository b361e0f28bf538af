#include "solver/parallel/load_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

int Planes::owner(int d, double x) const noexcept {
  const auto& p = at[static_cast<std::size_t>(d)];
  // the last plane not above x, among the interior ones
  const auto it = std::upper_bound(p.begin() + 1, p.end() - 1, x);
  return static_cast<int>(it - p.begin()) - 1;
}

Planes even_planes(const std::array<int, 3>& grid, const Vec3& box, const std::array<int, 3>& cells) {
  Planes p;
  for (int d = 0; d < 3; ++d) {
    auto& a = p.at[static_cast<std::size_t>(d)];
    const int n = grid[static_cast<std::size_t>(d)];
    for (int k = 0; k <= n; ++k) {
      const int c = cells[static_cast<std::size_t>(d)];
      a.push_back(k == n ? box[d] : (c > 0 ? box[d] * first_cell(k, c, n) / c : box[d] * k / n));
    }
  }
  return p;
}

int balance_layers(const Planes& planes, const std::array<int, 3>& cells, int axis) noexcept {
  const int n = static_cast<int>(planes.at[static_cast<std::size_t>(axis)].size()) - 1;
  return cells[static_cast<std::size_t>(axis)] > 0 ? cells[static_cast<std::size_t>(axis)] : 64 * n;
}

std::vector<long> layer_counts(const Planes& planes, const Vec3& box, const std::array<int, 3>& cells, int axis,
                               std::span<const Vec3> positions) {
  const int layers = balance_layers(planes, cells, axis);
  const double thick = box[axis] / layers;
  std::vector<long> counts(static_cast<std::size_t>(layers), 0);
  for (const Vec3& x : positions) ++counts[static_cast<std::size_t>(std::clamp(static_cast<int>(x[axis] / thick), 0, layers - 1))];
  return counts;
}

Planes balanced_planes(Planes planes, const Vec3& box, const std::array<int, 3>& cells, int axis,
                       std::span<const Vec3> positions, double min_width) {
  const std::vector<long> counts = layer_counts(planes, box, cells, axis, positions);
  return balanced_planes(std::move(planes), box, cells, axis, std::span<const long>(counts), min_width);
}

Planes balanced_planes(Planes planes, const Vec3& box, const std::array<int, 3>& cells, int axis,
                       std::span<const long> counts, double min_width) {
  const auto ax = static_cast<std::size_t>(axis);
  const int n = static_cast<int>(planes.at[ax].size()) - 1;
  if (n <= 1) return planes;
  const int layers = balance_layers(planes, cells, axis);
  if (counts.size() != static_cast<std::size_t>(layers))
    throw std::invalid_argument("balanced_planes: " + std::to_string(counts.size()) + " layer counts for " +
                                std::to_string(layers) + " layers");
  const double thick = box[axis] / layers;
  const int w = std::max(1, static_cast<int>(std::ceil(min_width / thick - 1e-12)));
  if (static_cast<long long>(w) * n > layers)
    throw std::invalid_argument("balanced_planes: " + std::to_string(n) + " slabs of at least " +
                                std::to_string(w) + " layers do not fit " + std::to_string(layers) + " layers");
  std::vector<long> prefix(static_cast<std::size_t>(layers) + 1, 0);
  for (int l = 0; l < layers; ++l)
    prefix[static_cast<std::size_t>(l) + 1] = prefix[static_cast<std::size_t>(l)] + counts[static_cast<std::size_t>(l)];
  // best[k][l]: the smallest largest-slab count of k slabs over layers [0, l); cut[k][l] its last cut
  const long inf = std::numeric_limits<long>::max();
  const auto L = static_cast<std::size_t>(layers);
  std::vector<std::vector<long>> best(static_cast<std::size_t>(n) + 1, std::vector<long>(L + 1, inf));
  std::vector<std::vector<int>> cut(static_cast<std::size_t>(n) + 1, std::vector<int>(L + 1, 0));
  best[0][0] = 0;
  for (int k = 1; k <= n; ++k)
    for (int l = k * w; l <= layers; ++l)
      for (int j = (k - 1) * w; j <= l - w; ++j) {
        const long prev = best[static_cast<std::size_t>(k) - 1][static_cast<std::size_t>(j)];
        if (prev == inf) continue;
        const long v = std::max(prev, prefix[static_cast<std::size_t>(l)] - prefix[static_cast<std::size_t>(j)]);
        if (v < best[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)]) {
          best[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)] = v;
          cut[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)] = j;
        }
      }
  auto& a = planes.at[ax];
  int l = layers;
  for (int k = n; k >= 1; --k) {
    a[static_cast<std::size_t>(k)] = k == n ? box[axis] : box[axis] * l / layers;
    l = cut[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)];
  }
  a[0] = 0.0;
  return planes;
}

Load load(const Planes& planes, std::span<const Vec3> positions) {
  std::array<int, 3> n{};
  for (std::size_t d = 0; d < 3; ++d) n[d] = static_cast<int>(planes.at[d].size()) - 1;
  Load r;
  r.counts.assign(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
  for (const Vec3& x : positions) {
    const int i = planes.owner(0, x.x), j = planes.owner(1, x.y), k = planes.owner(2, x.z);
    ++r.counts[static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k))];
  }
  const long max = *std::max_element(r.counts.begin(), r.counts.end());
  const double mean = static_cast<double>(positions.size()) / static_cast<double>(r.counts.size());
  r.max_over_mean = mean > 0 ? static_cast<double>(max) / mean : 1.0;
  return r;
}

}  // namespace cgcm::parallel
