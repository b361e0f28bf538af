#pragma once
// Gas-particle drag laws (paper §2.1 and appendix B).
//
// What every evaluator here returns, and the force split it belongs to:
//   The paper writes the total gas force on particle i as (§2.1)
//       f_{g->p,i} = -V_p grad(p_g) + f_{d,i}          (gas deviatoric stress ignored)
//   Each law below gives ONLY f_d, the drag part without the -V_p grad(p_g)
//   ("buoyancy" / mean-pressure-gradient) part, as a per-particle coefficient
//       f_d = gamma_p (u_g - v_p),      gamma_p [kg/s] = drag_coefficient(...)
//   where u_g is the interstitial (not superficial) gas velocity at the particle and
//   eps = 1 - phi the gas volume fraction there. The caller adds -V_p grad(p_g).
//   In a homogeneous steady suspension the total then is f_{g->p} = f_d / eps.
//
//   The matching two-fluid momentum-exchange coefficient (force per unit MIXTURE
//   volume per unit slip; the gas feels -beta (u_g - v_p) per unit volume) is
//       beta [kg/(m^3 s)] = n_p gamma_p = (1 - eps) gamma_p / V_p,   V_p = pi d^3/6,
//   i.e. exactly the sum of the particle drags in a volume, so a CFD-DEM gas sink
//   Phi_d = -sum_cell f_{g->p} / V_c and a continuum beta agree.
//
// Void-fraction guard: eps is clamped to [eps_floor, 1] before use (eps_floor
// default kDragVoidFloor = 0.2, below random close packing eps ~ 0.36, so it only
// catches mapping artefacts: overfull cells, eps <= 0, eps > 1 by round-off).
// Both phi = 1 - eps in beta and eps in gamma_p use the clamped value.
// Zero slip gives gamma_p finite and f_d = 0 (no 0/0). NaN inputs propagate.

#include <optional>
#include <string_view>

namespace cgcm::physics {

inline constexpr double kDragVoidFloor = 0.2;

// State of one particle as the drag laws see it. SI units.
struct DragState {
  double d = 0.0;      // particle diameter [m]
  double eps = 1.0;    // gas volume fraction at the particle, eps = 1 - phi [-]
  double slip = 0.0;   // |u_g - v_p|, interstitial slip speed [m/s]
  double rho_g = 0.0;  // gas density [kg/m^3]
  double mu_g = 0.0;   // gas dynamic viscosity [Pa s]
};

// Both laws use the same Reynolds number, based on the superficial slip:
//   Re = eps rho_g |u_g - v_p| d / mu_g   (eps clamped as above).
[[nodiscard]] double drag_reynolds(const DragState& s, double eps_floor = kDragVoidFloor) noexcept;

// ---- Wen & Yu (1966), the paper's law (§2.1), in the Gidaspow (1994) form --------------
//   C_d(Re) = 24/Re (1 + 0.15 Re^0.687)   for Re < re_newton (= 1000)
//           = 0.44                          for Re >= re_newton
//   f_d = (pi/8) C_d rho_g d^2 eps^(exponent+1) |u_g - v| (u_g - v)      [exponent = -2.65]
//       = 3 pi mu_g d eps^exponent (C_d Re / 24) (u_g - v)
//   beta = (3/4) C_d eps (1 - eps) rho_g |u_g - v| eps^exponent / d
//   eps enters twice: through Re (superficial slip eps|u_g - v|) and through the
//   voidage factor; in the Stokes limit f_d = 3 pi mu_g d eps^-2.65 (u_g - v).
//   The total force in homogeneous suspension, f_d/eps = 3 pi mu_g d eps^-4.65 U in terms
//   of the superficial slip U = eps |u_g - v| (Stokes limit), is the Wen & Yu (1966)
//   fluidization correlation (their eps^-4.7 on the single-particle drag at U).
//   As published the law jumps at Re = 1000: 24/1000 (1 + 0.15 1000^0.687) = 0.4382
//   below, 0.44 above (+0.4 %); it is kept as published.
struct WenYuParams {
  double re_newton = 1000.0;         // Re at which C_d switches to the Newton value
  double cd_newton = 0.44;           // Newton-regime C_d
  double voidage_exponent = -2.65;   // exponent on eps in beta (Stokes-limit f_d ~ eps^exponent)
  double eps_floor = kDragVoidFloor;
};

// C_d Re / 24 for Wen & Yu: the drag relative to Stokes drag of the same Re; finite at Re = 0.
[[nodiscard]] double wen_yu_stokes_correction(double re, const WenYuParams& p = {}) noexcept;
// C_d(Re) (infinite at Re = 0).
[[nodiscard]] double wen_yu_cd(double re, const WenYuParams& p = {}) noexcept;
// gamma_p [kg/s] with f_d = gamma_p (u_g - v_p).
[[nodiscard]] double wen_yu_coefficient(const DragState& s, const WenYuParams& p = {}) noexcept;

// ---- Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53, 489, monodisperse eq. -----
//   With phi = 1 - eps and Re = eps rho_g |u_g - v| d / mu_g (superficial slip):
//   F(phi, Re) = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//              + 0.413 Re / (24 eps^2) * (1/eps + 3 phi eps + 8.4 Re^-0.343)
//                                      / (1 + 10^(3 phi) Re^-(1 + 4 phi)/2)
//   F is the drag normalised by the Stokes drag on the superficial slip,
//   F = f_d / (3 pi mu_g d eps |u_g - v|), with f_d the force WITHOUT the mean pressure
//   gradient part (van der Hoef et al. 2005 define f_d = eps x total force). Hence
//   f_d = 3 pi mu_g d eps F (u_g - v),   beta = 18 mu_g eps (1 - eps) F / d^2.
//   Dilute Stokes limit: F -> 1, f_d -> 3 pi mu_g d (u_g - v), as Wen & Yu.
//   The inertial term is evaluated as (Re + ...)*Re^b/(Re^b + 10^(3 phi)), b = (1+4phi)/2,
//   which is exact and gives 0 at Re = 0.
struct BeetstraParams {
  double eps_floor = kDragVoidFloor;
};

// F(phi, Re) above; phi in [0, 1 - eps_floor] (clamped), Re >= 0.
[[nodiscard]] double beetstra_normalized_drag(double phi, double re, const BeetstraParams& p = {}) noexcept;
// gamma_p [kg/s] with f_d = gamma_p (u_g - v_p).
[[nodiscard]] double beetstra_coefficient(const DragState& s, const BeetstraParams& p = {}) noexcept;

// ---- Selectable law (per scene) ---------------------------------------------------------
enum class DragModel { wen_yu, beetstra };

[[nodiscard]] std::string_view to_string(DragModel m) noexcept;
// "wen_yu" / "wen-yu" / "wenyu" and "beetstra"; nullopt otherwise.
[[nodiscard]] std::optional<DragModel> parse_drag_model(std::string_view name) noexcept;

struct DragLaw {
  DragModel model = DragModel::wen_yu;  // the paper's law is the default
  WenYuParams wen_yu{};
  BeetstraParams beetstra{};

  // gamma_p [kg/s]: f_d = gamma_p (u_g - v_p), excluding -V_p grad p_g (see top of file).
  [[nodiscard]] double coefficient(const DragState& s) const noexcept;
  // |f_d| [N] = gamma_p * slip.
  [[nodiscard]] double force(const DragState& s) const noexcept { return coefficient(s) * s.slip; }
  // beta [kg/(m^3 s)] = (1 - eps) gamma_p / V_p, the two-fluid momentum-exchange coefficient.
  [[nodiscard]] double beta(const DragState& s) const noexcept;
  [[nodiscard]] double eps_floor() const noexcept;
};

// eps clamped to [eps_floor, 1]; NaN stays NaN.
[[nodiscard]] double clamp_void_fraction(double eps, double eps_floor) noexcept;
// beta from a per-particle coefficient: (1 - eps) gamma_p / (pi d^3 / 6), eps already clamped.
[[nodiscard]] double momentum_exchange_coefficient(double gamma_p, double eps, double d) noexcept;

}  // namespace cgcm::physics
