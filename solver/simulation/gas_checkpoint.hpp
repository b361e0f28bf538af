#pragma once
// The gas solver's state in a checkpoint and back: gas::GasState <-> the flat arrays of
// io::Checkpoint::Gas (face component d at d n + c), so that io needs no gas types and a
// gas-coupled run resumes bit for bit.
#include <optional>

#include "solver/gas/gas_solver.hpp"
#include "solver/io/checkpoint.hpp"

namespace cgcm::simulation {

[[nodiscard]] io::Checkpoint::Gas gas_checkpoint(const gas::GasState& state);
// The saved gas state, or nullopt for a checkpoint without one (a DEM-only run).
[[nodiscard]] std::optional<gas::GasState> gas_state(const io::Checkpoint& checkpoint);

}  // namespace cgcm::simulation
