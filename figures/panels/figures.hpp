#pragma once
// One definition per figure of Gu et al. (2019), each in figNN.cpp; registry.cpp lists them.
#include "figures/panels/figure.hpp"

namespace cgcm::figures {
FigureResult figure_02(const Context&);
FigureResult figure_03(const Context&);
FigureResult figure_04(const Context&);
FigureResult figure_05(const Context&);
FigureResult figure_06(const Context&);
FigureResult figure_07(const Context&);
FigureResult figure_08(const Context&);
FigureResult figure_09(const Context&);
FigureResult figure_10(const Context&);
FigureResult figure_11(const Context&);
FigureResult figure_12(const Context&);
FigureResult figure_13(const Context&);
FigureResult figure_14(const Context&);
FigureResult figure_15(const Context&);
FigureResult figure_16(const Context&);
FigureResult figure_17(const Context&);
FigureResult figure_18(const Context&);
FigureResult figure_19(const Context&);
FigureResult figure_20(const Context&);
FigureResult figure_21(const Context&);
}  // namespace cgcm::figures

namespace cgcm::figures {
// Figs. 6 and 8: a quantity vs T/v_t^2 per u_slip bin at phi = 0.465 (Fr_p = 286, <phi> = 0.3)
// with the two regime slopes; shear = true: mu_s (slopes 1, 1/2), false: -sigma:grad u_s (2, 3/2).
FigureResult slip_figure(const Context& ctx, bool shear);
}  // namespace cgcm::figures
