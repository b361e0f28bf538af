#pragma once
// Materials and the effective pair constants of eqs. (2.5)-(2.7), with the
// readings of errata #11 (1/G* = 2(2-nu)(1+nu)/Y + ...).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cgcm::dem {

struct Material {
  double youngs = 1e6;       // Y [Pa]
  double poisson = 0.42;     // nu
  double restitution = 0.9;  // e_p (per pair: the smaller of the two materials' values)
  double friction = 0.5;     // mu_p (per pair: the smaller of the two)
  double density = 1500.0;   // rho_s [kg/m^3]
};

inline constexpr double two_sqrt_five_sixths = 1.8257418583505538;  // 2 sqrt(5/6) of eqs. (2.3)-(2.4)

// beta of eq. (2.6a); beta <= 0, beta = 0 for e = 1.
[[nodiscard]] inline double damping_beta(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution coefficient must lie in (0, 1]");
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Material-pair constants that do not depend on the radii or masses.
struct PairConstants {
  double y_eff = 0.0;     // Y*, eq. (2.5a)
  double g_eff = 0.0;     // G*, eq. (2.7a) with errata #11
  double beta = 0.0;      // eq. (2.6a)
  double friction = 0.0;  // mu_p
  // 2 sqrt(5/6) beta sqrt(2 Y*) and 2 sqrt(5/6) beta sqrt(8 G*): the damping prefactors of
  // eqs. (2.3)-(2.4) once sqrt(S m*) = sqrt(2 Y* or 8 G*) sqrt(sqrt(r* delta) m*) is split
  double damp_n = 0.0;
  double damp_t = 0.0;
};

[[nodiscard]] inline PairConstants pair_constants(const Material& a, const Material& b) {
  PairConstants c;
  c.y_eff = 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs + (1.0 - b.poisson * b.poisson) / b.youngs);
  c.g_eff = 1.0 / (2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.youngs +
                   2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.youngs);
  c.beta = damping_beta(std::min(a.restitution, b.restitution));
  c.friction = std::min(a.friction, b.friction);
  c.damp_n = two_sqrt_five_sixths * c.beta * std::sqrt(2.0 * c.y_eff);
  c.damp_t = two_sqrt_five_sixths * c.beta * std::sqrt(8.0 * c.g_eff);
  return c;
}

// n x n table of PairConstants for a material list, indexed [mi * n + mj].
class MaterialTable {
 public:
  MaterialTable() = default;
  explicit MaterialTable(std::vector<Material> materials) : materials_(std::move(materials)) {
    const std::size_t n = materials_.size();
    table_.resize(n * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) table_[i * n + j] = pair_constants(materials_[i], materials_[j]);
  }
  [[nodiscard]] const PairConstants& operator()(std::uint32_t mi, std::uint32_t mj) const noexcept {
    return table_[mi * materials_.size() + mj];
  }
  [[nodiscard]] const std::vector<Material>& materials() const noexcept { return materials_; }
  [[nodiscard]] std::size_t size() const noexcept { return materials_.size(); }

 private:
  std::vector<Material> materials_;
  std::vector<PairConstants> table_;
};

}  // namespace cgcm::dem
