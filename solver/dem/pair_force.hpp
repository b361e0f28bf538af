#pragma once
// One recorded pair interaction, for the contact part of the stress virial, eq. (2.15):
// sigma_c = (1/V) sum_pairs r_ij (x) f_ij.
#include <cstdint>

#include "solver/math/vec3.hpp"

namespace cgcm::dem {

struct PairForce {
  std::uint32_t i = 0;   // owned entry index
  std::uint32_t j = 0;   // owned entry index of the partner (the owner when the partner is a ghost)
  Vec3 r_ij{};           // x_i - x_j (centre to centre, minimum image)
  Vec3 f_ij{};           // total force on i from j (normal + tangential + cohesion); j gets -f_ij
  bool in_contact = false;  // overlapping (false: cohesion across a gap only)
  // The partner's entry, owned or ghost (j itself for an owned partner). A ghost carries its
  // owner's id and radius, so these name the partner also when it is a copy of another
  // process's particle (a domain decomposition), which has no owned entry here (j is then
  // Particles::kNoLocalOwner).
  std::uint32_t j_entry = 0;
};

}  // namespace cgcm::dem
