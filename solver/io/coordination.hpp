#pragma once
// Coordination number per owned particle: the number of partners it overlaps.
#include <cstdint>
#include <span>
#include <vector>

#include "solver/dem/pair_force.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::io {

// From the pairs recorded by System::step_and_record: pairs with in_contact count for
// both partners (cohesion across a gap does not). n_owned entries.
[[nodiscard]] std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs,
                                                              std::size_t n_owned);

// From the current neighbour list and positions (no recorded step needed): pairs with
// |x_i - x_j| < r_i + r_j, ghost partners counted for their owner.
[[nodiscard]] std::vector<std::uint32_t> coordination_numbers(const dem::System& system);

}  // namespace cgcm::io
