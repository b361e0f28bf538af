#pragma once
// Coordination number per owned particle: the number of partners it overlaps.
#include <cstdint>
#include <span>
#include <vector>

#include "solver/dem/halo.hpp"
#include "solver/dem/pair_force.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::io {

// From the pairs recorded by System::step_and_record: pairs with in_contact count for
// both partners (cohesion across a gap does not). n_owned entries. Throws
// std::out_of_range for a partner without a local owner (a decomposed run: use the next).
[[nodiscard]] std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs,
                                                              std::size_t n_owned);

// The same over a domain decomposition (collective: every process of `halo` calls it with
// its System's particles and the pairs it recorded). Each pair is recorded by one process
// only, so a pair whose partner is a ghost (PairForce::j_entry) is counted on the ghost and
// the ghost counts are added onto their owners by the halo's reverse sum (Halo::fold, the
// one that carries ghost forces home, on a scratch force array). Each owned particle then
// has its global count, the serial run's for the same pairs.
[[nodiscard]] std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs,
                                                              const dem::Particles& particles, dem::Halo& halo);

// From the current neighbour list and positions (no recorded step needed): pairs with
// |x_i - x_j| < r_i + r_j, ghost partners counted for their owner.
[[nodiscard]] std::vector<std::uint32_t> coordination_numbers(const dem::System& system);

}  // namespace cgcm::io
