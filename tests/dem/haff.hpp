#pragma once
// Homogeneous cooling against Haff's law (used by the default and the slow test): the run of
// the accuracy sweeps, accuracy::haff_cooling (reproduce/accuracy/gas.hpp: Haff's law, g0 of
// eq. 3.6, e_eff of eq. 3.16, the fit), with the gas and sampling these tests fix.
#include <cstddef>

#include "reproduce/accuracy/gas.hpp"

namespace cgcm::dem::testing {

using accuracy::g0_eq_3_6;

struct HaffResult {
  double slope_measured;  // least-squares slope of 1/sqrt(T) against t after the transient
  double slope_haff;      // K/2
  double t_over_t0_end;   // T(end)/T(start of fit)
};

// n_side^3 spheres (d = 75 um, rho = 1500, nu = 0.42, e = 0.9, stiffness youngs, mu_p = 0.5 with
// friction) at phi; dt = t_c / 25 at 3 v_rms; starts from a jittered lattice (seed 42), drops the
// first `transient` (fraction of the run) while the pair structure forms, then fits 1/sqrt(T)
// sampled every 10 steps until T has fallen to `t_end_ratio` of its start-of-run value (Haff's
// prediction sets the run length).
inline HaffResult haff_cooling(std::size_t n_side, double phi, bool friction, double youngs, double v_rms,
                               double t_end_ratio, double transient = 0.15) {
  accuracy::GasSpec g;
  g.n_side = n_side;
  g.phi = phi;
  g.youngs = youngs;
  g.restitution = 0.9;
  g.v_rms = v_rms;
  g.k = 25.0;
  g.mu_p = friction ? 0.5 : 0.0;
  g.sample_every = 10;
  const accuracy::CoolingResult r = accuracy::haff_cooling(g, t_end_ratio, transient);
  return {r.slope, r.slope_haff, r.t_end_over_t0};
}

}  // namespace cgcm::dem::testing
