#pragma once
// Every particle alike: one radius, one mass, one material (every scene of the paper). The
// lane pair kernel (force_kernel.hpp) then broadcasts r, 1/m and the pair constants instead
// of gathering them per pair, and tests the range against one constant; the operands are
// the same values, so its results are the general kernel's bit for bit; so are the
// integrator's, which then kicks with one h/m and h/I (verlet.hpp). System finds it
// once per run (System::find_uniform_particles, agreed over the processes of a
// decomposition).
#include <cstdint>

namespace cgcm::dem {

struct UniformParticles {
  double radius = 0.0, inv_mass = 0.0;
  std::uint32_t material = 0;
  double mass = 0.0, inv_inertia = 0.0;  // for the integrator's element-wise kicks (verlet.hpp)
};

}  // namespace cgcm::dem
