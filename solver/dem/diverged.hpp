#pragma once
// The error of a state that cannot be continued: a non-finite position, velocity, angular
// velocity or force, or an exploding one (a particle that crosses more than its radius in
// one step, or a gas CFL number past the stable limit). `cgcm run` reports it as status
// "diverged"; every other exception of a run (a write error, a bad path, no memory) is
// "failed". The message names the particle (or cell), the step and the quantity.

#include <stdexcept>

namespace cgcm::dem {

class DivergedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A process of a domain decomposition whose own particles are sound, stopping at the step
// where another process's diverged (System: every process stops together); the run reports
// the other process's DivergedError.
class DivergedElsewhereError : public DivergedError {
 public:
  using DivergedError::DivergedError;
};

}  // namespace cgcm::dem
