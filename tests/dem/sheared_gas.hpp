#pragma once
// A homogeneous sheared granular gas (Lees-Edwards, no gas phase, no gravity) measured
// against the closures of Table 2: the whole-box T (eq. 2.16) and stress (eq. 2.15)
// averaged over a steady stretch, compared with p = rho_s H(phi) T (eqs. 3.4-3.5) and
// mu_s,c (eq. 3.10) at the measured T. Shared by the default and the slow test.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include "closures/non_cohesive.hpp"
#include "solver/dem/shear.hpp"
#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem::testing {

struct ShearedGasResult {
  double T = 0.0;          // mean T [m^2/s^2]
  double pressure = 0.0;   // mean p [Pa]
  double tau = 0.0;        // mean shear stress -sigma_xz [Pa]
  double p_ratio = 0.0;    // p / (rho_s H(phi) T): measured over eq. (3.5)
  double mu_ratio = 0.0;   // (tau / gamma_dot) / mu_s,c(phi, T): measured over eq. (3.10)
  double p_scatter = 0.0, mu_scatter = 0.0;  // standard error of the ratios from block means
  double rate_star = 0.0;  // gamma_dot d / sqrt(T)
};

// n_side^3 spheres (d = 75 um, rho = 1500, Y = 1 MPa, nu = 0.42, e_p = 0.9, mu_p = 0.5: the
// paper's particles) at phi, sheared at `rate`; `warm` strain units discarded, then the
// averages over `measure` strain units in `blocks` blocks, sampled every `every` steps.
inline ShearedGasResult sheared_gas_against_closures(std::size_t n_side, double phi, double rate, double warm,
                                                      double measure, std::size_t blocks = 4,
                                                      std::size_t every = 10) {
  constexpr double d = 75e-6, rho = 1500.0;
  PeriodicBox box;
  Particles p = granular_gas(n_side, d, phi, rho, std::sqrt(3.0) * 0.5 * rate * d, 23, box);
  box.shear_rate = rate;
  SystemConfig c;
  c.box = box;
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, rho}};
  c.effects = {true, true, CohesionModel::none};
  c.max_impact_speed = 1.0;
  add_streaming_profile(p, box, true);
  System s(c, std::move(p));
  const auto steps_for = [&](double strain) { return static_cast<std::size_t>(std::ceil(strain / (rate * s.dt()))); };
  s.run(steps_for(warm));

  closures::Parameters cp;  // Table 2 at the paper's e_p = 0.9, mu_p = 0.5
  cp.d = d;
  cp.rho_s = rho;
  std::vector<PairForce> pairs;
  const std::size_t per_block = steps_for(measure / static_cast<double>(blocks)) / every;
  std::vector<double> p_block, mu_block;
  ShearedGasResult r;
  for (std::size_t b = 0; b < blocks; ++b) {
    double T = 0.0, pr = 0.0, tau = 0.0;
    for (std::size_t k = 0; k < per_block; ++k) {
      s.run(every - 1);
      s.step_and_record(pairs);
      const StressTensor st = stress_tensor(s.particles(), pairs, s.box());
      T += peculiar_temperature(s.particles(), s.box());
      pr += st.pressure();
      tau += st.shear_stress();
    }
    const double n = static_cast<double>(per_block);
    T /= n, pr /= n, tau /= n;
    p_block.push_back(pr / closures::pressure(phi, T, cp));
    mu_block.push_back(tau / rate / closures::shear_viscosity_collisional(phi, T, cp));
    r.T += T / static_cast<double>(blocks);
    r.pressure += pr / static_cast<double>(blocks);
    r.tau += tau / static_cast<double>(blocks);
  }
  r.p_ratio = r.pressure / closures::pressure(phi, r.T, cp);
  r.mu_ratio = r.tau / rate / closures::shear_viscosity_collisional(phi, r.T, cp);
  const auto standard_error = [&](const std::vector<double>& x) {
    double m = 0.0, v = 0.0;
    for (double y : x) m += y / static_cast<double>(x.size());
    for (double y : x) v += (y - m) * (y - m) / static_cast<double>(x.size() - 1);
    return std::sqrt(v / static_cast<double>(x.size()));
  };
  r.p_scatter = standard_error(p_block);
  r.mu_scatter = standard_error(mu_block);
  r.rate_star = rate * d / std::sqrt(r.T);
  return r;
}

// One line of a sheared-gas result for the test log.
inline void report(const char* what, const ShearedGasResult& r) {
  std::printf("%s: T = %.4g m^2/s^2, gamma_dot d / sqrt(T) = %.3g, p = %.4g Pa, tau = %.4g Pa, p / eq. (3.5) = %.4f "
              "+- %.4f, mu_s / eq. (3.10) = %.4f +- %.4f\n",
              what, r.T, r.rate_star, r.pressure, r.tau, r.p_ratio, r.p_scatter, r.mu_ratio, r.mu_scatter);
}

}  // namespace cgcm::dem::testing
