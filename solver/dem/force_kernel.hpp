#pragma once
// The pair-force loop, instantiated once per effect set: PairLaw<...> x rotation x
// recording. No run-time test of which effects are on happens inside the loop.
#include <cmath>
#include <vector>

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

// Adds the pair forces (and torques when Rotation) of every listed pair to p.force and
// p.torque of both partners (ghost partners included: fold them afterwards). Updates the
// tangential history (one entry per list entry) when Law has one.
template <class Law, bool Rotation, bool Record>
void accumulate_pair_forces(Particles& p, const NeighbourList& nl, ContactHistory& history,
                            const MaterialTable& materials, [[maybe_unused]] const Law& law,
                            [[maybe_unused]] double dt, [[maybe_unused]] std::vector<PairForce>* record) {
  const std::uint32_t* first = nl.first().data();
  const std::uint32_t* partner = nl.partner().data();
  const Vec3* x = p.x.data();
  const Vec3* v = p.v.data();
  [[maybe_unused]] const Vec3* w = p.omega.data();
  const double* rad = p.radius.data();
  const double* inv_mass = p.inv_mass.data();
  const std::uint32_t* mat = p.material.data();
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  [[maybe_unused]] Vec3* hist = history.values.data();
  [[maybe_unused]] std::uint8_t* active = history.active.data();
  const std::size_t n_own = p.n_owned;

  for (std::size_t i = 0; i < n_own; ++i) {
    const Vec3 xi = x[i];
    const double ri = rad[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d = xi - x[j];
      const double r2 = norm2(d);
      const double sum = ri + rad[j];
      const double range = Law::range_factor * sum;
      if (r2 >= range * range) {
        if constexpr (Law::has_history) clear_history(active[k], hist[k]);
        continue;
      }
      const double dist = std::sqrt(r2);
      const Vec3 n = (1.0 / dist) * d;  // from j to i
      const double delta = sum - dist;   // overlap (< 0: surface gap)
      Vec3 f{};
      if (delta > 0.0) {
        const Vec3 vi = v[i];
        const double r_eff = ri * rad[j] / sum;
        const double m_eff = 1.0 / (inv_mass[i] + inv_mass[j]);
        const PairConstants& c = materials(mat[i], mat[j]);
        const Vec3 vij = vi - v[j];
        const double vn = dot(vij, n);
        const auto fn = Law::Normal::force(c, delta, r_eff, m_eff, vn);
        f = fn.total * n;
        if constexpr (Law::has_history) {
          // contact-point arms: |R_i| = r_i - delta/2, |R_j| = r_j - delta/2 (same point)
          const double ai = ri - 0.5 * delta, aj = rad[j] - 0.5 * delta;
          Vec3 vc = vij;
          if constexpr (Rotation) vc -= cross(ai * w[i] + aj * w[j], n);
          const Vec3 vt = vc - dot(vc, n) * n;
          const Vec3 ft = law.tangential.force(c, n, vt, fn.sqrt_r_delta, fn.sqrt_srd_m, fn.elastic, fn.total, dt, hist[k]);
          active[k] = 1;
          f += ft;
          if constexpr (Rotation) {
            const Vec3 nxft = cross(n, ft);  // T_i = R_i x f_t, R_i = -a_i n; T_j = R_j x (-f_t), R_j = a_j n
            ti -= ai * nxft;
            torque[j] -= aj * nxft;
          }
        }
      } else if constexpr (Law::has_history) {
        clear_history(active[k], hist[k]);
      }
      if constexpr (Law::cohesive) f -= law.cohesion.force(-delta, ri, rad[j]) * n;  // eqs. (2.8)/(2.10)
      fi += f;
      force[j] -= f;
      if constexpr (Record) {
        const std::uint32_t jo = j < n_own ? j : p.ghost_owner[j - n_own];
        record->push_back(PairForce{static_cast<std::uint32_t>(i), jo, d, f, delta > 0.0});
      }
    }
    force[i] += fi;
    if constexpr (Rotation) torque[i] += ti;
  }
}

}  // namespace cgcm::dem
