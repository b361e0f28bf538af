#include "solver/parallel/cell_halo.hpp"

#include <stdexcept>
#include <utility>
#include <string>

namespace cgcm::parallel {

namespace {
constexpr int kTag = 7401;
}

CellHalo::CellHalo(const Decomposition& dec, std::array<int, 3> ghost_lo, std::array<int, 3> ghost_hi,
                   std::shared_ptr<CellHaloTraffic> traffic)
    : dec_(&dec), glo_(ghost_lo), ghi_(ghost_hi),
      traffic_(traffic ? std::move(traffic) : std::make_shared<CellHaloTraffic>()) {
  for (int d = 0; d < 3; ++d) {
    if (dec.cells()[d] <= 0) throw std::invalid_argument("CellHalo: the decomposition has no gas grid");
    const auto [first, last] = dec.cell_range(d);
    lo_[d] = first;
    n_[d] = last - first;
    if (ghost_lo[d] < 0 || ghost_hi[d] < 0 || ghost_lo[d] > n_[d] || ghost_hi[d] > n_[d])
      throw std::invalid_argument("CellHalo: " + std::to_string(ghost_lo[d]) + " / " + std::to_string(ghost_hi[d]) +
                                  " ghost layers along axis " + std::to_string(d) + " need blocks of at least that many "
                                  "cells (this one has " + std::to_string(n_[d]) + "): use fewer processes along it");
    pad_[d] = glo_[d] + n_[d] + ghi_[d];
  }
}

template <class F>
void CellHalo::for_slab(int d, int first, int count, F&& f) const {
  std::array<int, 3> a{}, b{};  // padded local ranges [a, b) per axis
  for (int e = 0; e < 3; ++e) {
    a[e] = -glo_[e];
    b[e] = n_[e] + ghi_[e];
  }
  a[d] = first;
  b[d] = first + count;
  for (int k = a[2]; k < b[2]; ++k)
    for (int j = a[1]; j < b[1]; ++j)
      for (int i = a[0]; i < b[0]; ++i) f(index(i, j, k));
}

void CellHalo::exchange(int d, std::vector<double>& out, int to, std::vector<double>& in, int from) {
  in.resize(out.size());
  const std::uint64_t bytes = out.size() * sizeof(double);
  if (dec_->grid()[d] == 1) {
    in.swap(out);
    ++traffic_->local_wraps;
    traffic_->local_bytes += bytes;
    return;
  }
  ++traffic_->messages;
  traffic_->bytes += bytes;
  MPI_Sendrecv(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, to, kTag, in.data(), static_cast<int>(in.size()),
               MPI_DOUBLE, from, kTag, dec_->comm(), MPI_STATUS_IGNORE);
}

// Reverse: the upper ghost layers [n, n + g_hi) stand for the upper neighbour's cells
// [0, g_hi), the lower ones [-g_lo, 0) for the lower neighbour's [n - g_lo, n).
void CellHalo::sum_into_owners(std::span<double> f, int K) {
  const auto k = static_cast<std::size_t>(K);
  ++traffic_->sums;
  for (int d = 0; d < 3; ++d) {
    const int lo_rank = dec_->neighbour(d, 0), hi_rank = dec_->neighbour(d, 1);
    for (int dir = 0; dir < 2; ++dir) {  // 0: upper ghosts go up, 1: lower ghosts go down
      const int g = dir == 0 ? ghi_[d] : glo_[d];
      if (g == 0) continue;
      const int ghost_first = dir == 0 ? n_[d] : -glo_[d];
      const int owner_first = dir == 0 ? 0 : n_[d] - glo_[d];  // where the neighbour's ghosts land here
      out_.clear();
      for_slab(d, ghost_first, g, [&](std::size_t c) {
        for (std::size_t q = 0; q < k; ++q) {
          out_.push_back(f[k * c + q]);
          f[k * c + q] = 0.0;
        }
      });
      exchange(d, out_, dir == 0 ? hi_rank : lo_rank, in_, dir == 0 ? lo_rank : hi_rank);
      std::size_t m = 0;
      for_slab(d, owner_first, g, [&](std::size_t c) {
        for (std::size_t q = 0; q < k; ++q) f[k * c + q] += in_[m++];
      });
    }
  }
}

// Forward: the mirror image; the upper ghosts [n, n + g_hi) get the upper neighbour's
// cells [0, g_hi), the lower ones the lower neighbour's [n - g_lo, n).
void CellHalo::fill_ghosts(std::span<double> f, int K) {
  const auto k = static_cast<std::size_t>(K);
  ++traffic_->fills;
  for (int d = 0; d < 3; ++d) {
    const int lo_rank = dec_->neighbour(d, 0), hi_rank = dec_->neighbour(d, 1);
    for (int dir = 0; dir < 2; ++dir) {  // 0: fill the upper ghosts, 1: the lower ones
      const int g = dir == 0 ? ghi_[d] : glo_[d];
      if (g == 0) continue;
      const int source_first = dir == 0 ? 0 : n_[d] - glo_[d];  // what the neighbour needs from here
      const int ghost_first = dir == 0 ? n_[d] : -glo_[d];
      out_.clear();
      for_slab(d, source_first, g, [&](std::size_t c) {
        for (std::size_t q = 0; q < k; ++q) out_.push_back(f[k * c + q]);
      });
      exchange(d, out_, dir == 0 ? lo_rank : hi_rank, in_, dir == 0 ? hi_rank : lo_rank);
      std::size_t m = 0;
      for_slab(d, ghost_first, g, [&](std::size_t c) {
        for (std::size_t q = 0; q < k; ++q) f[k * c + q] = in_[m++];
      });
    }
  }
}

}  // namespace cgcm::parallel
