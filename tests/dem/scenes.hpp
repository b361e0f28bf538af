#pragma once
// Small scene builders shared by the DEM tests (and the benchmark).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::dem::testing {

using cgcm::dem::granular_gas;

// kinetic_energy, momentum, granular_temperature: solver/dem/observables.hpp
using dem::granular_temperature;
using dem::kinetic_energy;
using dem::momentum;

}  // namespace cgcm::dem::testing
