#pragma once
// The coupling's defaults that other layers restate (the scene's [gas] coupling_interval):
// header-only, so that solver/scene can name them without linking cgcm_coupling.

namespace cgcm::coupling {

// Default coupling interval, from tests/coupling/slow_coupling_interval.cpp (README table): from
// 5 to 100 DEM steps per gas step the mean slip changes by < 0.02 % and T by 1.3 % at 50,
// 2.2 % at 100, while the gas + coupling share of the wall time falls from 93 % to 60 % (50)
// and 42 % (100). 50 keeps T within ~1 % and the gas CFL small (dt_gas = 3.8e-5 s with the
// DEM's default soft Young's modulus).
inline constexpr int kDefaultDemStepsPerGasStep = 50;

}  // namespace cgcm::coupling
