#pragma once
// The gas side's view of the particles: read-only spans over per-particle arrays, no
// dependence on the DEM's storage (dem_coupling.hpp copies into this layout).
#include <span>

#include "solver/gas/grid.hpp"

namespace cgcm::coupling {


struct ParticleView {
  std::span<const Vec3> x;          // centre [m] (any position: the mapping wraps periodically)
  std::span<const Vec3> v;          // velocity [m/s]
  std::span<const double> radius;    // [m]
  std::span<const double> mass;      // [kg]

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

}  // namespace cgcm::coupling
