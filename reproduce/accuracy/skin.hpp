#pragma once
// Neighbour skin against a brute-force O(N^2) reference: every pair whose centre distance
// is below r_i + r_k (the contact range of a non-cohesive gas) must be in the engine's
// Verlet list at every step. The engine rebuilds when the displacement bound
// sum dt max|v| exceeds skin/2 (solver/dem/README.md), so it should miss none; the
// sweep counts misses, rebuilds and wall time per skin, and, for comparison, how many
// steps a list frozen at one instant stays complete (what a fixed rebuild interval, e.g.
// LAMMPS "neigh_modify every N check no", could afford).
#include <cstddef>

#include "reproduce/accuracy/gas.hpp"

namespace cgcm::accuracy {

struct SkinResult {
  double skin_fraction = 0.0;
  double missed_pair_steps = 0.0;  // (pair, step) with the pair in range but not listed
  double contact_pair_steps = 0.0; // (pair, step) in range (reference count)
  double rebuilds = 0.0;
  double steps_per_rebuild = 0.0;
  double frozen_steps_min = 0.0;   // fewest steps until a frozen list misses a contact
  double frozen_steps_mean = 0.0;
  double wall_s = 0.0;             // best unchecked run of timed_steps steps
  double listed_pairs_per_particle = 0.0;
};

// `gas` gives the scene (its skin_fraction is replaced by `skin_fraction`).
// `steps` checked steps; the wall time is the best of `timing_repeats` unchecked runs of
// `timed_steps` steps (timing_repeats = 0: no timing, wall_s stays 0).
[[nodiscard]] SkinResult skin_check(const GasSpec& gas, double skin_fraction, std::size_t steps,
                                    std::size_t timed_steps, int timing_repeats = 3, int frozen_starts = 3);

// Wall time of `steps` unchecked steps of the same gas with this skin (one run).
[[nodiscard]] double skin_wall(const GasSpec& gas, double skin_fraction, std::size_t steps);

}  // namespace cgcm::accuracy
