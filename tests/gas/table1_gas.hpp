#pragma once
// The gas of Table 1 (air), shared by the gas and coupling tests.
namespace cgcm::gas::test {
inline constexpr double kRhoG = 1.3;   // [kg/m^3]
inline constexpr double kMuG = 1.8e-5;  // [Pa s]
}  // namespace cgcm::gas::test
