#pragma once
// Tangential history keyed by particle ids: the pair key is (min id, max id) and the
// stored displacement is oriented from the smaller to the larger id, so it survives
// neighbour-list rebuilds, re-ordering and periodic wraps (ghosts carry their owner's id).
#include <cstdint>
#include <span>
#include <vector>

#include "solver/dem/history_store.hpp"
#include "solver/dem/neighbour_list.hpp"

namespace cgcm::dem {

class ContactHistory {
 public:
  // One displacement per neighbour-list entry (zero = no contact), and a flag per entry
  // that is set while the displacement is non-zero (the force loop tests the byte, not
  // the three doubles, for the many listed pairs that are not touching).
  std::vector<Vec3> values;
  std::vector<std::uint8_t> active;

  // Before a rebuild: move every non-zero entry into the id-keyed store (sized once for
  // the active entries: no rehash while it fills).
  void stash(const Particles& p, const NeighbourList& nl) {
    std::size_t n_active = 0;
    for (const std::uint8_t a : active) n_active += a != 0 ? 1u : 0u;
    store_.reserve(n_active);
    const auto& first = nl.first();
    const auto& partner = nl.partner();
    for (std::size_t i = 0; i + 1 < first.size(); ++i)
      for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
        if (!active[k]) continue;
        const Vec3& h = values[k];
        const std::uint32_t a = p.id[i], b = p.id[partner[k]];
        store_.emplace(pair_key(a, b), a < b ? h : -h);
      }
  }
  // After a rebuild: one entry per new list entry, taken from the store where present.
  // The store is released afterwards: it is only needed during a rebuild (kept, it would
  // hold 64-128 B per active contact between rebuilds).
  void restore(const Particles& p, const NeighbourList& nl) {
    const auto& first = nl.first();
    const auto& partner = nl.partner();
    const std::size_t n = nl.n_pairs();
    // The old entries are in the store: a list that outgrew them gives them back before the
    // new ones are allocated (assign would hold both, the peak memory of a dense packing).
    if (n > values.capacity()) std::vector<Vec3>().swap(values);
    if (n > active.capacity()) std::vector<std::uint8_t>().swap(active);
    values.assign(n, Vec3{});
    active.assign(n, 0);
    if (!store_.empty())
      for (std::size_t i = 0; i + 1 < first.size(); ++i)
        for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
          const std::uint32_t a = p.id[i], b = p.id[partner[k]];
          if (const Vec3* h = store_.find(pair_key(a, b))) {
            values[k] = a < b ? *h : -*h;
            active[k] = 1;
          }
        }
    store_.release();
  }
  // Histories given by id pairs (displacement oriented from id_a to id_b), e.g. from
  // another run's checkpoint, put into the current list; pairs not listed start at zero.
  void seed(const Particles& p, const NeighbourList& nl, std::span<const std::uint32_t> id_a,
            std::span<const std::uint32_t> id_b, std::span<const Vec3> displacement) {
    store_.reserve(id_a.size());
    for (std::size_t k = 0; k < id_a.size(); ++k)
      store_.emplace(pair_key(id_a[k], id_b[k]), id_a[k] < id_b[k] ? displacement[k] : -displacement[k]);
    restore(p, nl);
  }
  // The stash between stash() and restore(): a domain decomposition moves the entries of
  // pairs near its faces to the processes that list them next (halo.hpp).
  [[nodiscard]] HistoryStore& stashed() noexcept { return store_; }
  // Contacts with a non-zero history (for diagnostics and tests).
  [[nodiscard]] std::size_t n_active() const noexcept {
    std::size_t n = 0;
    for (const Vec3& h : values) n += (h.x != 0.0 || h.y != 0.0 || h.z != 0.0) ? 1u : 0u;
    return n;
  }
  // History of the pair (id_a, id_b) oriented from a to b, looked up in the current list.
  [[nodiscard]] Vec3 find(const Particles& p, const NeighbourList& nl, std::uint32_t id_a, std::uint32_t id_b) const {
    const auto& first = nl.first();
    const auto& partner = nl.partner();
    for (std::size_t i = 0; i + 1 < first.size(); ++i)
      for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
        const std::uint32_t a = p.id[i], b = p.id[partner[k]];
        if (a == id_a && b == id_b) return values[k];
        if (a == id_b && b == id_a) return -values[k];
      }
    return {};
  }

 private:
  HistoryStore store_;
};

}  // namespace cgcm::dem
