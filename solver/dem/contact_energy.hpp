#pragma once
// Elastic energy stored in the current contacts and cohesive pairs: the sum over the
// listed pairs of each part's elastic_energy (contact.hpp), with the same geometry and
// range test as the force kernel. Ghost partners carry their image position, so a pair
// across a periodic face counts once, like its force.
#include <cmath>

#include "solver/dem/contact.hpp"
#include "solver/dem/contact_history.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/neighbour_list.hpp"
#include "solver/dem/particles.hpp"

namespace cgcm::dem {

struct ContactEnergy {
  double normal = 0;      // Hertz, (8/15) Y* sqrt(r*) delta^{5/2} per contact
  double tangential = 0;  // Mindlin, (1/2) 8 G* sqrt(r* delta) |t|^2 per contact
  double cohesion = 0;    // vdW potential, <= 0 (zero at the range limit)
  [[nodiscard]] double total() const noexcept { return normal + tangential + cohesion; }
};

// `history` is read only when Law has one (it must then match `nl`, as after a step).
template <class Law>
[[nodiscard]] ContactEnergy contact_energy(const Particles& p, const NeighbourList& nl,
                                           [[maybe_unused]] const ContactHistory& history,
                                           const MaterialTable& materials, const Law& law) {
  ContactEnergy e;
  const auto& first = nl.first();
  const auto& partner = nl.partner();
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d = p.x[i] - p.x[j];
      const double r2 = norm2(d);
      const double range = Law::range_factor * (p.radius[i] + p.radius[j]);
      if (r2 >= range * range) continue;
      Contact c = contact_geometry(d, std::sqrt(r2), p.radius[i], p.radius[j]);
      if (c.delta > 0.0) {
        contact_kinematics<false, false>(c, materials(p.material[i], p.material[j]), p.inv_mass[i], p.inv_mass[j],
                                         p.v[i], p.v[j], p.omega[i], p.omega[j], 0.0);
        e.normal += law.normal.elastic_energy(c);
        if constexpr (Law::Tangential::active) e.tangential += law.tangential.elastic_energy(c, history.values[k]);
      }
      if constexpr (Law::cohesive) e.cohesion += law.cohesion.elastic_energy(c);
    }
  return e;
}

}  // namespace cgcm::dem
