#pragma once
// Tangential histories between a stash and a restore (contact_history.hpp), keyed by
// pair_key = (min id, max id): an open-addressing table with linear probing in one array of
// a power-of-two capacity at least twice the entries. A std::unordered_map allocated a node
// per active contact at every rebuild and followed a bucket chain per lookup: its emplace
// and find were ~8 % of a dense slug's run (perf, workstation Fr799_phi0.3).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/math/vec3.hpp"

namespace cgcm::dem {

[[nodiscard]] constexpr std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) noexcept {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

class HistoryStore {
 public:
  struct Entry {
    std::uint64_t key;
    Vec3 value;
  };
  // No pair_key is all ones (its smaller id is below the larger): the mark of a free slot.
  static constexpr std::uint64_t kFree = ~std::uint64_t{0};

  // Room for n entries without growing (the old entries are dropped).
  void reserve(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n) cap *= 2;
    slots_.assign(cap, Entry{kFree, {}});
    size_ = 0;
  }
  // Gives the memory back (the store lives only from a stash to the following restore).
  void release() noexcept {
    std::vector<Entry>().swap(slots_);
    size_ = 0;
  }
  // Inserts (key, value) unless key is present (as std::unordered_map::emplace); returns
  // whether it inserted.
  bool emplace(std::uint64_t key, const Vec3& value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Entry& e = slots_[index(key)];
    if (e.key == key) return false;
    e = {key, value};
    ++size_;
    return true;
  }
  // The value of key, or null.
  [[nodiscard]] const Vec3* find(std::uint64_t key) const noexcept {
    if (size_ == 0) return nullptr;
    const Entry& e = slots_[index(key)];
    return e.key == key ? &e.value : nullptr;
  }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  // f(key, value) for every entry, in slot order.
  template <class F>
  void for_each(F&& f) const {
    for (const Entry& e : slots_)
      if (e.key != kFree) f(e.key, e.value);
  }

 private:
  // The slot holding key, or the free slot where it goes (Fibonacci hashing of the key).
  [[nodiscard]] std::size_t index(std::uint64_t key) const noexcept {
    const std::size_t mask = slots_.size() - 1;
    std::size_t k = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
    while (slots_[k].key != key && slots_[k].key != kFree) k = (k + 1) & mask;
    return k;
  }
  void grow() {
    std::vector<Entry> old;
    old.swap(slots_);
    reserve(old.empty() ? 8 : old.size());  // twice the old capacity
    for (const Entry& e : old)
      if (e.key != kFree) {
        slots_[index(e.key)] = e;
        ++size_;
      }
  }

  std::vector<Entry> slots_;
  std::size_t size_ = 0;
};

}  // namespace cgcm::dem
