// The flat table that carries tangential histories across a rebuild (history_store.hpp),
// against std::unordered_map on the same keys: every value found, absent keys not found,
// emplace keeps the first value, growth past the reserved size, iteration visits each entry
// once; keys with a zero smaller id and the largest ids are ordinary keys.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <unordered_map>

#include "solver/dem/history_store.hpp"

namespace {

using cgcm::Vec3;
using cgcm::dem::HistoryStore;
using cgcm::dem::pair_key;

TEST(HistoryStore, AgreesWithAnUnorderedMap) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint32_t> id(0, 4000);
  std::unordered_map<std::uint64_t, Vec3> ref;
  HistoryStore store;
  store.reserve(100);  // grows past it below
  for (int k = 0; k < 5000; ++k) {
    const std::uint32_t a = id(rng), b = id(rng);
    if (a == b) continue;
    const Vec3 h{double(k), -double(a), 1e-9 * b};
    const bool fresh = ref.emplace(pair_key(a, b), h).second;
    EXPECT_EQ(store.emplace(pair_key(a, b), h), fresh);
  }
  ASSERT_EQ(store.size(), ref.size());
  for (const auto& [key, h] : ref) {
    const Vec3* found = store.find(key);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(found->x, h.x);  // the first value emplaced stays
    EXPECT_EQ(found->y, h.y);
    EXPECT_EQ(found->z, h.z);
  }
  EXPECT_EQ(store.find(pair_key(5000, 5001)), nullptr);
  std::size_t visited = 0;
  store.for_each([&](std::uint64_t key, const Vec3& h) {
    ++visited;
    ASSERT_EQ(ref.count(key), 1u);
    EXPECT_EQ(ref.at(key).x, h.x);
  });
  EXPECT_EQ(visited, ref.size());
  store.release();
  EXPECT_TRUE(store.empty());
  EXPECT_EQ(store.find(pair_key(1, 2)), nullptr);
}

TEST(HistoryStore, ExtremeIdsAreOrdinaryKeys) {
  HistoryStore store;  // no reserve: the first emplace allocates
  const std::uint32_t top = 0xffffffffu;
  EXPECT_TRUE(store.emplace(pair_key(0, 1), {1, 0, 0}));
  EXPECT_TRUE(store.emplace(pair_key(top - 1, top), {2, 0, 0}));
  EXPECT_TRUE(store.emplace(pair_key(0, top), {3, 0, 0}));
  EXPECT_NE(pair_key(top - 1, top), HistoryStore::kFree);
  EXPECT_EQ(store.find(pair_key(1, 0))->x, 1.0);  // either order of the ids
  EXPECT_EQ(store.find(pair_key(top, top - 1))->x, 2.0);
  EXPECT_EQ(store.find(pair_key(top, 0))->x, 3.0);
  store.reserve(4);  // drops the entries
  EXPECT_EQ(store.find(pair_key(0, 1)), nullptr);
  EXPECT_EQ(store.size(), 0u);
}

}  // namespace
