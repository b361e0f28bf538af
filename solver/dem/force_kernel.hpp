#pragma once
// The pair-force loop, instantiated once per effect set: PairLaw<...> x rotation x
// recording. No run-time test of which effects are on happens inside the loop. The loop
// owns the geometry, Newton's third law, the torques and the history storage; the law's
// parts only turn a Contact into forces (contact.hpp). The non-recording kernel evaluates
// the pairs in range four at a time in lanes (accumulate_pair_forces_lanes), bit for bit
// the scalar kernel (accumulate_pair_forces_scalar), whenever the law's parts are written
// over the number type (LaneLaw; Hertz, Mindlin and both vdW models are).
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <vector>

#include "solver/dem/contact.hpp"
#include "solver/dem/contact_history.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/neighbour_list.hpp"
#include "solver/dem/pair_force.hpp"
#include "solver/dem/pair_law.hpp"
#include "solver/dem/particles.hpp"
#include "solver/dem/uniform_particles.hpp"
#include "solver/math/lanes.hpp"

namespace cgcm::dem {

// The arrays both pair kernels read and write, taken once per call (one list of them).
struct PairArrays {
  const std::uint32_t* first;
  const std::uint32_t* partner;
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  const double* rad;
  const double* inv_mass;
  const std::uint32_t* mat;
  Vec3* force;
  Vec3* torque;
  Vec3* hist;
  std::uint8_t* active;
  std::size_t n_own;
};
[[nodiscard]] inline PairArrays pair_arrays(Particles& p, const NeighbourList& nl, ContactHistory& history) noexcept {
  return {nl.first().data(),  nl.partner().data(),   p.x.data(),      p.v.data(),         p.omega.data(),
          p.radius.data(),    p.inv_mass.data(),     p.material.data(), p.force.data(),   p.torque.data(),
          history.values.data(), history.active.data(), p.n_owned};
}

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
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // lane vectors by value between inline functions only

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
// to each part; the parts never see the particle arrays. One pair at a time; Record
// appends every pair in range to *record (the stress virial at snapshots).
template <class Law, bool Rotation, bool Record>
void accumulate_pair_forces_scalar(Particles& p, const NeighbourList& nl, ContactHistory& history,
                            const MaterialTable& materials, [[maybe_unused]] const Law& law,
                            [[maybe_unused]] double dt, [[maybe_unused]] std::vector<PairForce>* record) {
  [[maybe_unused]] const auto [first, partner, x, v, w, rad, inv_mass, mat, force, torque, hist, active, n_own] =
      pair_arrays(p, nl, history);
  [[maybe_unused]] Vec3 no_hist{};
  [[maybe_unused]] std::uint8_t no_flag = 0;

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

// The law's parts accept a ContactOf<V4> (four pairs, one per lane) and return lanes.
template <class Law>
concept LaneLaw =
    requires(const Law& law, const ContactOf<lanes::V4>& c) {
      { law.normal.force(c) } -> std::same_as<NormalResultOf<lanes::V4>>;
    } &&
    (!Law::Tangential::active ||
     requires(const Law& law, const ContactOf<lanes::V4>& c, const NormalResultOf<lanes::V4>& fn, lanes::Vec3V& h) {
       { law.tangential.force(c, fn, h) } -> std::same_as<lanes::Vec3V>;
     }) &&
    (!Law::cohesive || requires(const Law& law, const ContactOf<lanes::V4>& c) {
      { law.cohesion.force(c) } -> std::same_as<lanes::V4>;
    });

// accumulate_pair_forces_scalar<Law, Rotation, false>, bit for bit, with the pairs in range
// evaluated four at a time. The list is scanned in order (the range test and clear_history
// of pairs out of range as in the scalar loop) into a buffer of the pairs in range; the
// buffer is then evaluated in blocks of four lanes (across particles i), whose Contact,
// normal, tangential and cohesive forces are the parts' own formulas on lanes (the scalar
// arithmetic per lane; every branch both sides then a select); the lanes are then added one
// by one in list order to f_i, force[j], torque[j], and f_i, t_i go to force[i], torque[i]
// after the last pair of i and before any pair of a later particle (no later pair touches
// force[i]: an owned partner j > i), so every sum is formed in the same order. Scanning and
// evaluating in separate loops keeps the scan's few values in registers. Uniform: every
// particle is `u` (UniformParticles).
template <class Law, bool Rotation, bool Uniform>
CGCM_SIMD_CLONES void accumulate_pair_forces_lanes(Particles& p, const NeighbourList& nl, ContactHistory& history,
                                                   const MaterialTable& materials, const Law& law, double dt,
                                                   [[maybe_unused]] const UniformParticles& u) {
  using lanes::V4;
  using lanes::Vec3V;
  constexpr int W = lanes::width;
  constexpr int B = 16 * W;  // the buffer of pairs in range, a whole number of blocks
  constexpr bool Tangential = Law::Tangential::active;
  [[maybe_unused]] const auto [first, partner, x, v, w, rad, inv_mass, mat, force, torque, hist, active, n_own] =
      pair_arrays(p, nl, history);
  if (n_own == 0) return;
  const std::uint32_t n_pairs = first[n_own];

  // the buffer: pairs in range, in list order
  alignas(32) double bdx[B], bdy[B], bdz[B], br2[B], bri[B], brj[B];
  std::uint32_t bi[B], bj[B], bk[B];
  // lane results of one block
  alignas(32) double fx[W], fy[W], fz[W];
  alignas(32) double hx[W], hy[W], hz[W], tix[W], tiy[W], tiz[W], tjx[W], tjy[W], tjz[W];
  alignas(32) std::int64_t touch[W];

  // Uniform: the radius and the squared range as locals (a reference could alias the
  // history stores, so the compiler would reload it per pair), the range once,
  const double r_u = u.radius;
  const double range_u = Law::range_factor * (r_u + r_u);
  [[maybe_unused]] const double range2_u = range_u * range_u;
  // and the pair's constants, r* and m* once (the same formulas on the same values)
  [[maybe_unused]] LanePairConstants<V4> uniform_constants;
  [[maybe_unused]] V4 uniform_r_eff{}, uniform_m_eff{};
  if constexpr (Uniform) {
    const PairConstants& c = materials(u.material, u.material);
    uniform_constants = {lanes::splat<V4>(c.y_eff), lanes::splat<V4>(c.g_eff), lanes::splat<V4>(c.friction),
                         lanes::splat<V4>(c.damp_n), lanes::splat<V4>(c.damp_t)};
    uniform_r_eff = lanes::splat<V4>(effective_radius(r_u, r_u));
    uniform_m_eff = lanes::splat<V4>(effective_mass(u.inv_mass, u.inv_mass));
  }

  // The running sums of the particle `next`, the first whose force[i] += f_i is to come.
  std::size_t next = 0;
  Vec3 fi{}, ti{};
  const auto flush_before = [&](std::size_t end) __attribute__((always_inline)) {  // every i < end is complete
    for (; next < end; ++next) {
      force[next] += fi;
      if constexpr (Rotation) torque[next] += ti;
      fi = {};
      ti = {};
    }
  };

  // The block of buffer entries o .. o + m - 1 (m <= W; idle lanes copy lane o, never applied).
  const auto evaluate = [&](int o, int m) __attribute__((always_inline)) {
    const auto lane = [&](int l) __attribute__((always_inline)) { return o + (l < m ? l : 0); };
    const auto gather = [&](auto f) __attribute__((always_inline)) { return V4{f(0), f(1), f(2), f(3)}; };
    const auto from = [&](const double* a) __attribute__((always_inline)) {
      return m == W ? lanes::load<V4>(a + o) : gather([&](int l) { return a[lane(l)]; });
    };
    const auto gather3 = [&](const Vec3* a, const std::uint32_t* idx) __attribute__((always_inline)) {
      return Vec3V{gather([&](int l) { return a[idx[lane(l)]].x; }), gather([&](int l) { return a[idx[lane(l)]].y; }),
                   gather([&](int l) { return a[idx[lane(l)]].z; })};
    };

    const Vec3V dv{from(bdx), from(bdy), from(bdz)};
    const V4 r_i = Uniform ? lanes::splat<V4>(r_u) : from(bri);
    const V4 r_j = Uniform ? r_i : from(brj);
    ContactOf<V4> c = contact_geometry<V4>(dv, lanes::sqrt(from(br2)), r_i, r_j);
    const lanes::M4 touching = c.delta > 0.0;
    Vec3V f{};
    if (touching[0] | touching[1] | touching[2] | touching[3]) {
      LanePairConstants<V4> pc;
      V4 r_eff, m_eff;
      if constexpr (Uniform) {
        pc = uniform_constants;
        r_eff = uniform_r_eff;
        m_eff = uniform_m_eff;
      } else {
        const PairConstants* pcl[W];
        for (int l = 0; l < W; ++l) pcl[l] = &materials(mat[bi[lane(l)]], mat[bj[lane(l)]]);
        pc = {gather([&](int l) { return pcl[l]->y_eff; }), gather([&](int l) { return pcl[l]->g_eff; }),
              gather([&](int l) { return pcl[l]->friction; }), gather([&](int l) { return pcl[l]->damp_n; }),
              gather([&](int l) { return pcl[l]->damp_t; })};
        r_eff = effective_radius(c.r_i, c.r_j);
        m_eff = effective_mass(gather([&](int l) { return inv_mass[bi[lane(l)]]; }),
                               gather([&](int l) { return inv_mass[bj[lane(l)]]; }));
      }
      contact_kinematics_given<Rotation, Tangential>(c, pc, r_eff, m_eff, gather3(v, bi), gather3(v, bj),
                                                     gather3(w, bi), gather3(w, bj), dt);
      const NormalResultOf<V4> fn = law.normal.force(c);
      Vec3V ft = fn.total * c.n;
      if constexpr (Tangential) {
        Vec3V h = gather3(hist, bk);
        const Vec3V t = law.tangential.force(c, fn, h);
        ft += t;
        lanes::store(hx, h.x);
        lanes::store(hy, h.y);
        lanes::store(hz, h.z);
        if constexpr (Rotation) {
          const Vec3V nxft = cross(c.n, t);
          const Vec3V tq_i = c.a_i * nxft, tq_j = c.a_j * nxft;
          lanes::store(tix, tq_i.x);
          lanes::store(tiy, tq_i.y);
          lanes::store(tiz, tq_i.z);
          lanes::store(tjx, tq_j.x);
          lanes::store(tjy, tq_j.y);
          lanes::store(tjz, tq_j.z);
        }
      }
      f = lanes::select(touching, ft, f);
    }
    if constexpr (Law::cohesive) f -= law.cohesion.force(c) * c.n;  // eqs. (2.8)/(2.10)
    lanes::store(fx, f.x);
    lanes::store(fy, f.y);
    lanes::store(fz, f.z);
    std::memcpy(touch, &touching, sizeof touch);

    for (int l = 0; l < m; ++l) {  // in list order
      const std::uint32_t j = bj[o + l], k = bk[o + l];
      flush_before(bi[o + l]);
      if (touch[l]) {
        if constexpr (Law::has_history) {
          hist[k] = Vec3{hx[l], hy[l], hz[l]};
          active[k] = 1;
          if constexpr (Rotation) {
            ti -= Vec3{tix[l], tiy[l], tiz[l]};
            torque[j] -= Vec3{tjx[l], tjy[l], tjz[l]};
          }
        }
      } else if constexpr (Law::has_history) {
        clear_history(active[k], hist[k]);
      }
      const Vec3 fl{fx[l], fy[l], fz[l]};
      fi += fl;
      force[j] -= fl;
    }
  };

  std::size_t i = 0;
  std::uint32_t k = 0;
  while (k < n_pairs) {
    // scan the list from k into the buffer until it holds B pairs in range or the list ends
    int n = 0;
    while (k < n_pairs && n < B) {
      while (first[i + 1] <= k) ++i;  // the particle of entry k (particles without entries skipped)
      const Vec3 xi = x[i];
      const double ri = Uniform ? r_u : rad[i];
      const std::uint32_t end = first[i + 1];
      for (; k < end && n < B; ++k) {
        const std::uint32_t j = partner[k];
        const Vec3 d = xi - x[j];
        const double r2 = norm2(d);
        const double rj = Uniform ? r_u : rad[j];
        const double range = Law::range_factor * (ri + rj);
        const bool out = Uniform ? r2 >= range2_u : r2 >= range * range;
        // written in any case and kept (n advanced) only in range: no branch on the range test
        bdx[n] = d.x;
        bdy[n] = d.y;
        bdz[n] = d.z;
        br2[n] = r2;
        if constexpr (!Uniform) {
          bri[n] = ri;
          brj[n] = rj;
        }
        bi[n] = static_cast<std::uint32_t>(i);
        bj[n] = j;
        bk[n] = k;
        if constexpr (Law::has_history) {
          if (out & (active[k] != 0)) clear_history(active[k], hist[k]);
        }
        n += out ? 0 : 1;
      }
    }
    for (int o = 0; o < n; o += W) evaluate(o, n - o < W ? n - o : W);
  }
  flush_before(n_own);
}

// The kernel System runs: lanes without recording when the law allows (Uniform: every
// particle is `u`), else scalar.
template <class Law, bool Rotation, bool Record, bool Uniform = false>
void accumulate_pair_forces(Particles& p, const NeighbourList& nl, ContactHistory& history,
                            const MaterialTable& materials, const Law& law, double dt,
                            std::vector<PairForce>* record, const UniformParticles& u = {}) {
  if constexpr (!Record && LaneLaw<Law>)
    accumulate_pair_forces_lanes<Law, Rotation, Uniform>(p, nl, history, materials, law, dt, u);
  else
    accumulate_pair_forces_scalar<Law, Rotation, Record>(p, nl, history, materials, law, dt, record);
}

#pragma GCC diagnostic pop

}  // namespace cgcm::dem
