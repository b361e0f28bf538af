// Sweep 3 reduced: the engine's Verlet list never misses a contact of the brute-force
// O(N^2) reference at the default skin (0.3 d) or a thin one (0.05 d); a list frozen at
// one instant lasts longer than the engine's rebuild interval (the displacement rule is
// conservative); a thinner skin rebuilds more often.
#include <gtest/gtest.h>

#include "reproduce/accuracy/skin.hpp"

namespace cgcm::accuracy {
namespace {

TEST(Skin, NoMissedContactsAndConservativeRebuilds) {
  GasSpec g;
  g.n_side = 8;
  g.phi = 0.3;
  g.restitution = 1.0;
  double previous_rebuilds = 0;
  for (double f : {0.3, 0.05}) {
    const SkinResult r = skin_check(g, f, 300, 1, 1, 2);
    EXPECT_EQ(r.missed_pair_steps, 0.0) << "skin " << f;
    EXPECT_GT(r.contact_pair_steps, 1000.0) << "the check saw contacts";
    EXPECT_GE(r.frozen_steps_min, r.steps_per_rebuild) << "skin " << f;
    EXPECT_GT(r.rebuilds, previous_rebuilds) << "skin " << f;
    previous_rebuilds = r.rebuilds;
  }
}

TEST(Skin, ZeroSkinMissesWithAFrozenList) {
  // the reference can see misses: with no skin a list frozen at one step is stale at the next
  GasSpec g;
  g.n_side = 8;
  g.phi = 0.3;
  g.restitution = 1.0;
  const SkinResult r = skin_check(g, 0.0, 50, 1, 1, 1);
  EXPECT_EQ(r.missed_pair_steps, 0.0);
  EXPECT_EQ(r.steps_per_rebuild, 1.0);
  EXPECT_LT(r.frozen_steps_min, 5.0);
}

}  // namespace
}  // namespace cgcm::accuracy
