#include "solver/physics/drag.hpp"

#include <cmath>
#include <numbers>

namespace cgcm::physics {

namespace {
constexpr double kPi = std::numbers::pi;
}

double clamp_void_fraction(double eps, double eps_floor) noexcept {
  if (std::isnan(eps)) return eps;
  if (eps < eps_floor) return eps_floor;
  if (eps > 1.0) return 1.0;
  return eps;
}

double momentum_exchange_coefficient(double gamma_p, double eps, double d) noexcept {
  const double v_p = kPi * d * d * d / 6.0;
  return (1.0 - eps) * gamma_p / v_p;
}

double drag_reynolds(const DragState& s, double eps_floor) noexcept {
  const double eps = clamp_void_fraction(s.eps, eps_floor);
  return eps * s.rho_g * s.slip * s.d / s.mu_g;
}

// ---- Wen & Yu -------------------------------------------------------------------------
double wen_yu_stokes_correction(double re, const WenYuParams& p) noexcept {
  if (re < p.re_newton) return 1.0 + 0.15 * std::pow(re, 0.687);  // Schiller-Naumann
  return p.cd_newton * re / 24.0;
}

double wen_yu_cd(double re, const WenYuParams& p) noexcept {
  if (re < p.re_newton) return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
  return p.cd_newton;
}

double wen_yu_coefficient(const DragState& s, const WenYuParams& p) noexcept {
  const double eps = clamp_void_fraction(s.eps, p.eps_floor);
  const double re = eps * s.rho_g * s.slip * s.d / s.mu_g;
  // gamma_p = (pi/8) C_d rho_g d^2 eps^(n+1) |w| = 3 pi mu d eps^n (C_d Re/24), n = -2.65.
  return 3.0 * kPi * s.mu_g * s.d * std::pow(eps, p.voidage_exponent) * wen_yu_stokes_correction(re, p);
}

// ---- Beetstra et al. (2007) -----------------------------------------------------------
double beetstra_normalized_drag(double phi, double re, const BeetstraParams& p) noexcept {
  const double eps = clamp_void_fraction(1.0 - phi, p.eps_floor);
  const double ph = 1.0 - eps;
  const double eps2 = eps * eps;
  const double low_re = 10.0 * ph / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(ph));
  if (!(re > 0.0)) return low_re;  // the inertial term vanishes like Re^(1.157 + 2 phi)
  const double b = 0.5 * (1.0 + 4.0 * ph);
  const double re_b = std::pow(re, b);
  // 0.413 Re/(24 eps^2) (1/eps + 3 phi eps + 8.4 Re^-0.343) / (1 + 10^(3phi) Re^-b),
  // numerator and denominator multiplied by Re^b.
  const double numer = re * (1.0 / eps + 3.0 * ph * eps) + 8.4 * std::pow(re, 1.0 - 0.343);
  const double inertial = 0.413 / (24.0 * eps2) * numer * re_b / (re_b + std::pow(10.0, 3.0 * ph));
  return low_re + inertial;
}

double beetstra_coefficient(const DragState& s, const BeetstraParams& p) noexcept {
  const double eps = clamp_void_fraction(s.eps, p.eps_floor);
  const double re = eps * s.rho_g * s.slip * s.d / s.mu_g;
  // f_d = 3 pi mu d (eps |w|) F: Stokes drag on the superficial slip times F; excludes -V_p grad p.
  return 3.0 * kPi * s.mu_g * s.d * eps * beetstra_normalized_drag(1.0 - eps, re, p);
}

// ---- selection ------------------------------------------------------------------------
std::string_view to_string(DragModel m) noexcept {
  switch (m) {
    case DragModel::wen_yu: return "wen_yu";
    case DragModel::beetstra: return "beetstra";
  }
  return "unknown";
}

std::optional<DragModel> parse_drag_model(std::string_view name) noexcept {
  if (name == "wen_yu" || name == "wen-yu" || name == "wenyu") return DragModel::wen_yu;
  if (name == "beetstra") return DragModel::beetstra;
  return std::nullopt;
}

double DragLaw::coefficient(const DragState& s) const noexcept {
  switch (model) {
    case DragModel::wen_yu: return wen_yu_coefficient(s, wen_yu);
    case DragModel::beetstra: return beetstra_coefficient(s, beetstra);
  }
  return std::nan("");
}

double DragLaw::eps_floor() const noexcept {
  return model == DragModel::wen_yu ? wen_yu.eps_floor : beetstra.eps_floor;
}

double DragLaw::beta(const DragState& s) const noexcept {
  return momentum_exchange_coefficient(coefficient(s), clamp_void_fraction(s.eps, eps_floor()), s.d);
}

}  // namespace cgcm::physics
