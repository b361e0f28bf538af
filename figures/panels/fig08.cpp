// Figure 8: -sigma:grad u_s d/(rho_s v_t^3) vs T/v_t^2 for slip velocities at phi = 0.465,
// Fr_p = 286, <phi> = 0.3; slopes 2 (low T) and 3/2 (high T). Drawn by slip_figure (fig06.cpp)
// from bins_phi_T_uslip.csv; the regimes are split at the J_coll,g = J_0 crossover (errata #24).
#include "figures/panels/figures.hpp"

namespace cgcm::figures {
FigureResult figure_08(const Context& ctx) { return slip_figure(ctx, false); }
}  // namespace cgcm::figures
