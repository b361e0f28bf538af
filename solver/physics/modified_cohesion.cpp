#include "solver/physics/modified_cohesion.hpp"

#include <cmath>
#include <string>

#include "solver/physics/root_finding.hpp"

namespace cgcm::physics {

double vdw_potential(double hamaker, double s, double r_i, double r_k) noexcept {
  const double two_rr = 2.0 * r_i * r_k;
  const double p = s * (2.0 * (r_i + r_k) + s);
  const double q = p + 2.0 * two_rr;
  return -hamaker / 6.0 * (two_rr / p + two_rr / q + std::log(p / q));
}

double vdw_work(double hamaker, double s_a, double s_b, double r_i, double r_k) noexcept {
  return vdw_potential(hamaker, s_b, r_i, r_k) - vdw_potential(hamaker, s_a, r_i, r_k);
}

double plain_vdw_force(double hamaker, double s, double r_i, double r_k, double s_min) noexcept {
  if (s >= vdw_cutoff(r_i, r_k)) return 0.0;
  if (s <= s_min) return vdw_force(hamaker, s_min, r_i, r_k);
  return vdw_force(hamaker, s, r_i, r_k);
}

double cohesive_energy_real(double s_min_real, double r_i, double r_k) noexcept {
  const double s_max = vdw_cutoff(r_i, r_k);
  return vdw_force(1.0, s_min_real, r_i, r_k) * s_min_real + vdw_work(1.0, s_min_real, s_max, r_i, r_k);
}

double cohesive_energy_soft(const ModifiedCohesion& m, double r_i, double r_k) noexcept {
  const double s_max = vdw_cutoff(r_i, r_k);
  const double plateau = m.theta * vdw_force(1.0, m.s_min_real, r_i, r_k);
  // int_{s_min^S}^{s_max} F(1, s - s_o) ds = int_{s_min^S - s_o}^{s_max - s_o} F(1, u) du
  return plateau * m.s_min_soft + vdw_work(1.0, m.s_min_soft - m.s_o, s_max - m.s_o, r_i, r_k);
}

ModifiedCohesion solve_modified_cohesion(const ModifiedCohesionInputs& in) {
  if (!(in.young_real > 0.0) || !(in.young_soft > 0.0) || !(in.s_min_real > 0.0) || !(in.r_i > 0.0) ||
      !(in.r_k > 0.0)) {
    throw std::invalid_argument("solve_modified_cohesion: Y^R, Y^S, s_min^R, r_i, r_k must be > 0");
  }
  if (in.young_soft > in.young_real) {
    throw std::invalid_argument("solve_modified_cohesion: Y^S > Y^R (the model softens, theta <= 1)");
  }
  ModifiedCohesion m;
  m.theta = std::pow(in.young_soft / in.young_real, 0.4);  // errata #9
  m.A_soft_over_A_real = m.theta;
  m.s_min_real = in.s_min_real;
  m.s_max = vdw_cutoff(in.r_i, in.r_k);
  if (!(in.s_min_real < m.s_max)) {
    throw ModifiedCohesionError("solve_modified_cohesion: s_min^R >= s_max = (r_i + r_k)/4");
  }
  if (m.theta == 1.0) {
    m.s_min_soft = in.s_min_real;
    m.s_o = 0.0;
    return m;
  }
  const double r_i = in.r_i;
  const double r_k = in.r_k;
  const double f_real = vdw_force(1.0, in.s_min_real, r_i, r_k);
  const double plateau = m.theta * f_real;
  const RootTolerance tol{0.0, 4.0 * 2.220446049250313e-16, 300};

  // eq. (2.11): F(1, delta) = theta F(1, s_min^R), delta = s_min^S - s_o.
  auto eq211 = [&](double delta) { return vdw_force(1.0, delta, r_i, r_k) / plateau - 1.0; };
  if (!(eq211(m.s_max) < 0.0)) {
    throw ModifiedCohesionError("solve_modified_cohesion: eq. (2.11) has no solution below s_max (theta = " +
                                std::to_string(m.theta) + " too small)");
  }
  double delta = 0.0;
  try {
    delta = bracketed_root(eq211, in.s_min_real, m.s_max, tol, "eq. (2.11)");
  } catch (const RootFindingError& e) {
    throw ModifiedCohesionError(std::string("solve_modified_cohesion: ") + e.what());
  }

  // eq. (2.12) in s_o, scaled by the real cohesive energy:
  //   R(s_o) = [theta F_R (delta + s_o) + int_delta^{s_max - s_o} F(1,u) du] / E_R - 1,
  // dR/ds_o = [theta F_R - F(1, s_max - s_o)] / E_R > 0 for s_o < s_max - delta.
  const double e_real = cohesive_energy_real(in.s_min_real, r_i, r_k);
  auto eq212 = [&](double s_o) {
    return (plateau * (delta + s_o) + vdw_work(1.0, delta, m.s_max - s_o, r_i, r_k)) / e_real - 1.0;
  };
  const double s_o_hi = m.s_max - delta;
  if (!(eq212(s_o_hi) >= 0.0)) {
    throw ModifiedCohesionError(
        "solve_modified_cohesion: eq. (2.12) has no solution: the soft plateau up to s_max holds less than "
        "the real cohesive energy (theta = " +
        std::to_string(m.theta) + ")");
  }
  try {
    m.s_o = bracketed_root(eq212, 0.0, s_o_hi, tol, "eq. (2.12)");
  } catch (const RootFindingError& e) {
    throw ModifiedCohesionError(std::string("solve_modified_cohesion: ") + e.what());
  }
  m.s_min_soft = delta + m.s_o;
  return m;
}

double modified_vdw_force(double hamaker_real, double s, double r_i, double r_k,
                          const ModifiedCohesion& m) noexcept {
  if (s >= vdw_cutoff(r_i, r_k)) return 0.0;
  if (s <= m.s_min_soft) return vdw_force(m.A_soft_over_A_real * hamaker_real, m.s_min_real, r_i, r_k);
  return vdw_force(hamaker_real, s - m.s_o, r_i, r_k);
}

}  // namespace cgcm::physics
