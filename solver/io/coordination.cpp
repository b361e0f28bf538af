#include "solver/io/coordination.hpp"

#include <stdexcept>
#include <string>

namespace cgcm::io {

std::vector<std::uint32_t> coordination_numbers(std::span<const dem::PairForce> pairs, std::size_t n_owned) {
  std::vector<std::uint32_t> z(n_owned, 0);
  for (const dem::PairForce& pf : pairs) {
    if (!pf.in_contact) continue;
    if (pf.i >= n_owned || pf.j >= n_owned)
      throw std::out_of_range("coordination_numbers: pair (" + std::to_string(pf.i) + ", " + std::to_string(pf.j) +
                              ") refers past the " + std::to_string(n_owned) + " owned particles");
    ++z[pf.i];
    ++z[pf.j];
  }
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
