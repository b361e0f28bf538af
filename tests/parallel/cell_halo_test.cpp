// Ghost layers of the gas blocks (cell_halo.hpp), at 1-4 ranks: a forward fill gives every
// ghost the value of the cell it stands for, exactly; a TSC deposit into the block and its
// ghost layers, summed into the owners, equals the serial periodic deposit
// (coupling::stencil_1d) to 1e-14 on the cell-centre and the face lattices (only the
// summation order differs), and conserves the deposited total.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "solver/coupling/kernel.hpp"
#include "solver/parallel/cell_halo.hpp"

namespace cgcm::parallel {
namespace {

const std::array<int, 3> kCells{6, 5, 9};
constexpr double kH = 0.01;

Vec3 box() { return {kCells[0] * kH, kCells[1] * kH, kCells[2] * kH}; }
int wrap(int i, int n) { return ((i % n) + n) % n; }
double cell_value(int i, int j, int k) { return 1.0 + i + 10.0 * j + 100.0 * k; }

TEST(CellHalo, FillGivesEveryGhostItsCell) {
  const Decomposition dec(MPI_COMM_WORLD, box(), {0, 0, 0}, kCells);
  CellHalo halo(dec, {1, 1, 1}, {2, 2, 2});
  std::vector<double> f(2 * halo.size(), std::numeric_limits<double>::quiet_NaN());
  const auto& n = halo.cells();
  const auto& lo = halo.first_cell();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t c = halo.index(i, j, k);
        f[2 * c] = cell_value(lo[0] + i, lo[1] + j, lo[2] + k);
        f[2 * c + 1] = -f[2 * c];
      }
  halo.fill_ghosts(f, 2);
  long wrong = 0;
  for (int k = -1; k < n[2] + 2; ++k)
    for (int j = -1; j < n[1] + 2; ++j)
      for (int i = -1; i < n[0] + 2; ++i) {
        const double want = cell_value(wrap(lo[0] + i, kCells[0]), wrap(lo[1] + j, kCells[1]), wrap(lo[2] + k, kCells[2]));
        const std::size_t c = halo.index(i, j, k);
        wrong += (f[2 * c] != want || f[2 * c + 1] != -want) ? 1 : 0;
      }
  long total = 0;
  MPI_Allreduce(&wrong, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, 0);
}

// Unwrapped TSC nodes and weights of coordinate x on the lattice at (i + offset) h: the
// formulas of coupling::stencil_1d without the periodic wrap.
struct Nodes {
  int first = 0;
  std::array<double, 3> w{};
};
Nodes tsc(double x, double offset) {
  const double xi = x / kH - offset;
  const double f = std::floor(xi + 0.5);
  const double t = xi - f;
  return {static_cast<int>(f) - 1, {0.5 * (0.5 - t) * (0.5 - t), 0.75 - t * t, 0.5 * (0.5 + t) * (0.5 + t)}};
}

// Deposit (q, q v_x) of random particles onto the lattice with offsets `offset` (0.5: cell
// centres, 0: the lower faces) and compare with the serial periodic deposit.
void expect_serial_deposit(const Vec3& offset, std::array<int, 3> ghost_hi) {
  const Decomposition dec(MPI_COMM_WORLD, box(), {0, 0, 0}, kCells);
  CellHalo halo(dec, {1, 1, 1}, ghost_hi);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t nc = static_cast<std::size_t>(kCells[0]) * kCells[1] * kCells[2];
  std::vector<double> serial(2 * nc, 0.0), mine(2 * halo.size(), 0.0);
  double q_total = 0.0;
  for (int p = 0; p < 3000; ++p) {
    Vec3 x{box().x * u(rng), box().y * u(rng), box().z * u(rng)};
    if (p % 97 == 0) x[p % 3] = dec.plane(p % 3, 1);  // some exactly on a cut plane
    const double q = 1.0 + u(rng), vx = u(rng) - 0.5;
    q_total += q;
    std::array<coupling::Stencil1D, 3> s;
    std::array<Nodes, 3> t;
    for (int d = 0; d < 3; ++d) {
      s[static_cast<std::size_t>(d)] = coupling::stencil_1d(x[d], kH, offset[d], kCells[d], coupling::MappingKernel::tsc);
      t[static_cast<std::size_t>(d)] = tsc(x[d], offset[d]);
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          const double w = s[0].w[a] * s[1].w[b] * s[2].w[c];
          const std::size_t cell = static_cast<std::size_t>(s[0].idx[a]) +
                                   kCells[0] * (static_cast<std::size_t>(s[1].idx[b]) + kCells[1] * static_cast<std::size_t>(s[2].idx[c]));
          serial[2 * cell] += w * q;
          serial[2 * cell + 1] += w * q * vx;
        }
    if (!dec.owns(x)) continue;
    const auto& lo = halo.first_cell();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          const double w = t[0].w[a] * t[1].w[b] * t[2].w[c];
          const std::size_t cell =
              halo.index(t[0].first + a - lo[0], t[1].first + b - lo[1], t[2].first + c - lo[2]);
          mine[2 * cell] += w * q;
          mine[2 * cell + 1] += w * q * vx;
        }
  }
  halo.sum_into_owners(mine, 2);
  const auto& n = halo.cells();
  const auto& lo = halo.first_cell();
  double worst = 0.0, largest = 0.0, sum = 0.0, ghosts = 0.0;
  for (int k = -1; k < n[2] + ghost_hi[2]; ++k)
    for (int j = -1; j < n[1] + ghost_hi[1]; ++j)
      for (int i = -1; i < n[0] + ghost_hi[0]; ++i) {
        const std::size_t c = halo.index(i, j, k);
        const bool inside = i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
        if (!inside) {
          ghosts += std::abs(mine[2 * c]) + std::abs(mine[2 * c + 1]);
          continue;
        }
        const std::size_t g = static_cast<std::size_t>(lo[0] + i) +
                              kCells[0] * (static_cast<std::size_t>(lo[1] + j) + kCells[1] * static_cast<std::size_t>(lo[2] + k));
        for (std::size_t q = 0; q < 2; ++q) {
          worst = std::max(worst, std::abs(mine[2 * c + q] - serial[2 * g + q]));
          largest = std::max(largest, std::abs(serial[2 * g + q]));
        }
        sum += mine[2 * c];
      }
  double all[3] = {}, local[3] = {worst, sum, ghosts};
  MPI_Allreduce(local, all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(local + 1, all + 1, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_LT(all[0], 1e-14 * largest);
  EXPECT_NEAR(all[1], q_total, 1e-13 * q_total);
  EXPECT_EQ(all[2], 0.0) << "ghost layers are zero after the sum";
}

TEST(CellHalo, DepositOnCellCentresEqualsTheSerialOne) { expect_serial_deposit({0.5, 0.5, 0.5}, {1, 1, 1}); }
TEST(CellHalo, DepositOnXFacesEqualsTheSerialOne) { expect_serial_deposit({0.0, 0.5, 0.5}, {2, 1, 1}); }

// The counters: per operation one message per (cut axis, direction), each slab spanning the
// padded extent of the axes before it and the padded extent of the later ones, K doubles a
// cell; an uncut axis wraps in place (no message). Two halos may share one counter.
TEST(CellHalo, CountsMessagesAndBytesOfEachExchange) {
  const Decomposition dec(MPI_COMM_WORLD, box(), {0, 0, 0}, kCells);
  auto shared = std::make_shared<CellHaloTraffic>();
  CellHalo halo(dec, {1, 1, 1}, {2, 2, 2}, shared), other(dec, {1, 1, 1}, {2, 2, 2}, shared);
  std::vector<double> f(2 * halo.size(), 1.0);
  halo.fill_ghosts(f, 2);
  other.sum_into_owners(f, 2);
  halo.sum_into_owners(std::span<double>(f.data(), halo.size()), 1);
  std::uint64_t messages = 0, bytes = 0, wraps = 0, wrapped = 0;
  const auto& pad = halo.padded();
  for (int d = 0; d < 3; ++d) {
    const std::uint64_t across = static_cast<std::uint64_t>(pad[(d + 1) % 3]) * static_cast<std::uint64_t>(pad[(d + 2) % 3]);
    const std::uint64_t layers = 1 + 2;  // lower + upper
    const std::uint64_t per_op = dec.grid()[d] > 1 ? 2 : 0, b = layers * across * sizeof(double);
    messages += per_op * 3;
    bytes += per_op > 0 ? b * (2 + 2 + 1) : 0;
    wraps += per_op > 0 ? 0 : 2 * 3;
    wrapped += per_op > 0 ? 0 : b * (2 + 2 + 1);
  }
  EXPECT_EQ(shared->fills, 1u);
  EXPECT_EQ(shared->sums, 2u);
  EXPECT_EQ(halo.traffic().messages, messages);
  EXPECT_EQ(other.traffic().bytes, bytes);
  EXPECT_EQ(shared->local_wraps, wraps);
  EXPECT_EQ(shared->local_bytes, wrapped);
  halo.reset_traffic();
  EXPECT_EQ(other.traffic().messages, 0u);
  CellHalo own(dec, {1, 1, 1}, {1, 1, 1});
  own.fill_ghosts(std::span<double>(f.data(), own.size()), 1);
  EXPECT_EQ(own.traffic().fills, 1u);
  EXPECT_EQ(shared->fills, 0u);
}

TEST(CellHalo, BlocksThinnerThanTheGhostLayersAreAClearError) {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  const Decomposition dec(MPI_COMM_WORLD, {n * kH, 1.0, 1.0}, {n, 1, 1}, {n, 10, 10});  // one cell per rank
  EXPECT_THROW(CellHalo(dec, {1, 1, 1}, {2, 1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::parallel
