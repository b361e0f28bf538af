#pragma once
// The pair-force loop, instantiated once per effect set: PairLaw<...> x rotation x
// recording. No run-time test of which effects are on happens inside the loop. The loop
// owns the geometry, Newton's third law, the torques and the history storage; the law's
// parts only turn a Contact into forces (contact.hpp).
#include <cmath>
#include <vector>

#include "solver/dem/contact.hpp"
#include "solver/dem/contact_history.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/neighbour_list.hpp"
#include "solver/dem/pair_force.hpp"
#include "solver/dem/pair_law.hpp"
#include "solver/dem/particles.hpp"

namespace cgcm::dem {

// End a contact's history: most listed pairs are not touching, so only the flag byte is
// read for them and the displacement is written only when a contact actually ends.
inline void clear_history(std::uint8_t& active, Vec3& h) noexcept {
  if (active) {
    h = {};
    active = 0;
  }
}

// Force on i of a touching pair: normal part, then the tangential part (its history
// updated and flagged) and the torque of its force about both centres from the arms,
// T_i = R_i x f_t, T_j = R_j x (-f_t), R_i = -a_i n, R_j = a_j n. Cohesion is added by the
// caller (it also acts across gaps).
template <class Law, bool Rotation>
[[gnu::always_inline]] inline Vec3 touching_force(const Law& law, const Contact& c, [[maybe_unused]] Vec3& hist,
                                                  [[maybe_unused]] std::uint8_t& active,
                                                  [[maybe_unused]] Vec3& torque_i,
                                                  [[maybe_unused]] Vec3& torque_j) noexcept {
  const NormalResult fn = law.normal.force(c);
  Vec3 f = fn.total * c.n;
  if constexpr (Law::Tangential::active) {
    const Vec3 ft = law.tangential.force(c, fn, hist);
    active = 1;
    f += ft;
    if constexpr (Rotation) {
      const Vec3 nxft = cross(c.n, ft);
      torque_i -= c.a_i * nxft;
      torque_j -= c.a_j * nxft;
    }
  }
  return f;
}

// Adds the pair forces (and torques when Rotation) of every listed pair to p.force and
// p.torque of both partners (ghost partners included: fold them afterwards). Updates the
// tangential history (one entry per list entry) when Law has one. The pair's Contact is
// built once (geometry for every pair in range, kinematics for touching ones) and handed
// to each part; the parts never see the particle arrays.
template <class Law, bool Rotation, bool Record>
void accumulate_pair_forces(Particles& p, const NeighbourList& nl, ContactHistory& history,
                            const MaterialTable& materials, [[maybe_unused]] const Law& law,
                            [[maybe_unused]] double dt, [[maybe_unused]] std::vector<PairForce>* record) {
  const std::uint32_t* first = nl.first().data();
  const std::uint32_t* partner = nl.partner().data();
  const Vec3* x = p.x.data();
  const Vec3* v = p.v.data();
  const Vec3* w = p.omega.data();
  const double* rad = p.radius.data();
  const double* inv_mass = p.inv_mass.data();
  const std::uint32_t* mat = p.material.data();
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  [[maybe_unused]] Vec3* hist = history.values.data();
  [[maybe_unused]] std::uint8_t* active = history.active.data();
  [[maybe_unused]] Vec3 no_hist{};
  [[maybe_unused]] std::uint8_t no_flag = 0;
  const std::size_t n_own = p.n_owned;

  for (std::size_t i = 0; i < n_own; ++i) {
    const Vec3 xi = x[i];
    const double ri = rad[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d = xi - x[j];
      const double r2 = norm2(d);
      const double range = Law::range_factor * (ri + rad[j]);
      if (r2 >= range * range) {
        if constexpr (Law::has_history) clear_history(active[k], hist[k]);
        continue;
      }
      Contact c = contact_geometry(d, std::sqrt(r2), ri, rad[j]);
      Vec3 f{};
      if (c.delta > 0.0) {
        contact_kinematics<Rotation, Law::Tangential::active>(c, materials(mat[i], mat[j]), inv_mass[i],
                                                              inv_mass[j], v[i], v[j], w[i], w[j], dt);
        if constexpr (Law::has_history) f = touching_force<Law, Rotation>(law, c, hist[k], active[k], ti, torque[j]);
        else f = touching_force<Law, Rotation>(law, c, no_hist, no_flag, ti, torque[j]);
      } else if constexpr (Law::has_history) {
        clear_history(active[k], hist[k]);
      }
      if constexpr (Law::cohesive) f -= law.cohesion.force(c) * c.n;  // eqs. (2.8)/(2.10)
      fi += f;
      force[j] -= f;
      if constexpr (Record) {
        const std::uint32_t jo = j < n_own ? j : p.ghost_owner[j - n_own];
        record->push_back(PairForce{static_cast<std::uint32_t>(i), jo, d, f, c.delta > 0.0, j});
      }
    }
    force[i] += fi;
    if constexpr (Rotation) torque[i] += ti;
  }
}

}  // namespace cgcm::dem
