#pragma once
// Stress-controlled simple shear (beyond the paper, issue 16 §4): the Lees-Edwards images
// (periodic_box.hpp) slide at a speed U = gamma_dot L_z that is not imposed but driven, as a
// rigid plate of mass M per unit area of the sliding face pulled by the applied shear stress
// tau_a against the box's own tau = -sigma_xz (eq. 2.15, shear.hpp):
//
//     M dU/dt = tau_a - tau.
//
// A material with a yield stress then comes to rest under tau_a below it and flows above it,
// which an imposed rate cannot show (an imposed-rate box at gamma_dot -> 0 shear-bands).
// In steady flow the time mean of tau is tau_a (dU/dt averages to zero), so the mean rate is
// the flow curve's gamma_dot(tau_a). The plate is a numerical device, not a wall: with
// M = m (the particles' mass per area, rho_b L_z) the rate relaxes in the momentum-diffusion
// time rho_b L_z^2 / mu_s of the box itself; a lighter plate follows tau faster and noisier.
//
// tau is measured every `interval` steps (a recorded step: the stress virial needs the pair
// forces) and U advanced by one explicit step of interval dt: the material's relaxation
// (~1e4 steps and more) is far slower, so the update is stable and its lag negligible.
#include <cmath>
#include <cstdint>

namespace cgcm::dem {

struct ShearStressControl {
  double stress = 0.0;          // tau_a [Pa]
  double plate_mass = 0.0;      // M [kg/m^2]
  std::uint64_t interval = 10;  // steps between measurements of tau

  // Whether the step just completed (the system's step count) measures tau and moves U.
  [[nodiscard]] bool due(std::uint64_t steps) const noexcept { return steps % interval == 0; }
  // The image speed for the next `interval` steps of dt, from U and the measured tau.
  [[nodiscard]] double next_velocity(double u, double tau, double dt) const noexcept {
    return u + (static_cast<double>(interval) * dt) * (stress - tau) / plate_mass;
  }
};

}  // namespace cgcm::dem
