#include "figures/panels/figures.hpp"

namespace cgcm::figures {

const std::vector<FigureDef>& registry() {
  static const std::vector<FigureDef> defs{
      {2, "trace of the stress vs rate of dilation", figure_02},
      {3, "pressure vs T; p/(rho_s T) vs phi", figure_03},
      {4, "snapshots of T, div u_s, vertical u_s (non-cohesive, <phi> = 0.1)", figure_04},
      {5, "bulk viscosity vs T; mu_b/(rho_s d sqrt T) vs phi", figure_05},
      {6, "shear viscosity vs T for slip velocities", figure_06},
      {7, "scaled shear viscosity vs phi, high and low T", figure_07},
      {8, "PTE production vs T for slip velocities", figure_08},
      {9, "scaled PTE production vs phi, high and low T", figure_09},
      {10, "J_0 and J_u vs phi", figure_10},
      {11, "snapshots of phi (non-cohesive, cohesive) and T (cohesive)", figure_11},
      {12, "cohesive pressure vs T", figure_12},
      {13, "coordination number vs T (cohesive)", figure_13},
      {14, "cohesive pressure correction vs phi", figure_14},
      {15, "shear stress vs T, non-cohesive and cohesive", figure_15},
      {16, "excess shear stress vs phi, raw and x/W(x)-rescaled", figure_16},
      {17, "cohesive PTE production vs T at div u_s = 0", figure_17},
      {18, "normal stresses over the trace vs phi", figure_18},
      {19, "drag-law independence", figure_19},
      {20, "mapping-mesh size", figure_20},
      {21, "(phi, T) sample counts per snapshot", figure_21},
  };
  return defs;
}

}  // namespace cgcm::figures
