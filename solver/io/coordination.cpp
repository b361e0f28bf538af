#include "solver/io/coordination.hpp"

#include <stdexcept>
#include <string>

namespace cgcm::io {

std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs, std::size_t n_owned) {
  std::vector<std::uint32_t> z(n_owned, 0);
  for (const dem::PairForce& pf : pairs) {
    if (!pf.in_contact) continue;
    if (pf.j == dem::Particles::kNoLocalOwner)
      throw std::out_of_range("coordination_numbers: pair of entry " + std::to_string(pf.i) +
                              " with another process's particle (entry " + std::to_string(pf.j_entry) +
                              "): count over the decomposition's halo");
    if (pf.i >= n_owned || pf.j >= n_owned)
      throw std::out_of_range("coordination_numbers: pair (" + std::to_string(pf.i) + ", " + std::to_string(pf.j) +
                              ") refers past the " + std::to_string(n_owned) + " owned particles");
    ++z[pf.i];
    ++z[pf.j];
  }
  return z;
}

std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs, const dem::Particles& p,
                                                dem::Halo& halo) {
  const std::size_t entries = p.x.size();
  // Only force and torque are touched by fold (Halo's contract); counts stay exact in doubles.
  dem::Particles tally;
  tally.force.assign(entries, Vec3{});
  tally.torque.assign(entries, Vec3{});
  for (const dem::PairForce& pf : pairs) {
    if (!pf.in_contact) continue;
    if (pf.i >= p.n_owned || pf.j_entry >= entries)
      throw std::out_of_range("coordination_numbers: pair (" + std::to_string(pf.i) + ", entry " +
                              std::to_string(pf.j_entry) + ") refers past the " + std::to_string(p.n_owned) +
                              " owned particles or the " + std::to_string(entries) + " entries");
    tally.force[pf.i].x += 1.0;
    tally.force[pf.j_entry].x += 1.0;
  }
  halo.fold(tally);
  std::vector<std::uint32_t> z(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) z[i] = static_cast<std::uint32_t>(tally.force[i].x);
  return z;
}

std::vector<std::uint32_t> coordination_numbers(const dem::System& system) {
  const dem::Particles& p = system.particles();
  const auto& first = system.neighbours().first();
  const auto& partner = system.neighbours().partner();
  std::vector<std::uint32_t> z(p.n_owned, 0);
  for (std::size_t i = 0; i < p.n_owned && i + 1 < first.size(); ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const double sum = p.radius[i] + p.radius[j];
      if (cgcm::norm2(p.x[i] - p.x[j]) >= sum * sum) continue;
      ++z[i];
      ++z[j < p.n_owned ? j : p.ghost_owner[j - p.n_owned]];
    }
  return z;
}

}  // namespace cgcm::io
