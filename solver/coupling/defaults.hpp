#pragma once
// The coupling's defaults that other layers restate (the scene's [gas] coupling_interval):
// header-only, so that solver/scene can name them without linking cgcm_coupling.

namespace cgcm::coupling {

// Default coupling interval, from tests/coupling/slow_coupling_interval.cpp (README table), which
// steps the DEM at dt = 7.52e-7 s (Table 1's particles, safety 0.5): from 5 to 100 DEM steps
// per gas step the mean slip changes by < 0.02 % and T by 1.3 % at 50, 2.2 % at 100, while the
// gas + coupling share of the wall time falls from 93 % to 60 % (50) and 42 % (100). A gas step
// of 50 x 7.52e-7 = 3.8e-5 s keeps T within ~1 % and the gas CFL small. The DEM's default
// step is twice that one (dem::default_safety = 1), so the same gas step is 25 DEM steps.
inline constexpr int kDefaultDemStepsPerGasStep = 25;

// The gas CFL number of a coupled scene at the terminal velocity, v_t dt_gas / h (dt_gas = the
// coupling interval times the DEM step), above which `cgcm info` warns and suggests an
// interval that halves it. Interstitial gas speeds in clusters reach several v_t: the
// workstation Fr_p = 799 case (d = 300 um) ran at 0.26 with the default interval and diverged
// at 11 tau_p^St when the gas CFL passed 1 (about 4 v_t); the Fr_p = 286 and Beetstra cases
// (d = 145-150 um, 0.11) ran the quick profile's 30 tau_p^St; the d = 75 um cases run at 0.04.
inline constexpr double kWarnGasCflAtTerminalVelocity = 0.15;

}  // namespace cgcm::coupling
