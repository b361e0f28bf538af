#include "solver/io/run_output.hpp"

#include "solver/io/checkpoint.hpp"
#include "solver/io/coordination.hpp"
#include "solver/io/hdf5_identity.hpp"
#include "solver/io/snapshot.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

RunOutput::RunOutput(fs::path dir, RunInfo run, OutputOptions options)
    : dir_(std::move(dir)), run_(std::move(run)), options_(options) {
  {
    h5::QuietErrors quiet;
    check_may_overwrite(checkpoint_file(), run_.run_id, options_.overwrite_foreign);
  }
  if (options_.vtk) vtk_.emplace(dir_, run_.run_id, options_.overwrite_foreign, options_.durable);
}

fs::path RunOutput::checkpoint_file() const { return checkpoint_path(dir_); }
fs::path RunOutput::snapshot_file(std::uint64_t step) const { return snapshot_path(dir_ / "hdf5", step); }

RunOutput::Written RunOutput::snapshot(const dem::System& system, std::span<const dem::PairForce> pairs,
                                       const CellGrid* grid, std::span<const FieldView> fields) {
  Written w;
  if (grid) validate_fields(*grid, fields);
  if (vtk_) {
    const auto z = coordination_numbers(pairs, system.particles().n_owned);
    w.particles_vtp = vtk_->write_particles(system.particles(), z, system.time(), system.steps());
    if (grid) w.fields_vti = vtk_->write_fields(*grid, fields, system.time(), system.steps());
  }
  if (options_.hdf5) {
    Snapshot s = make_snapshot(system, pairs, run_);
    if (grid) {
      GasFields gas;
      gas.grid = *grid;
      for (const FieldView& f : fields)
        gas.fields.push_back({f.name, f.units, f.components, std::vector<double>(f.values.begin(), f.values.end())});
      s.gas = std::move(gas);
    }
    const fs::path file = snapshot_file(system.steps());
    write_snapshot(file, s, {options_.overwrite_foreign, options_.durable});
    w.snapshot_h5 = file;
  }
  return w;
}

fs::path RunOutput::checkpoint(const dem::System& system, std::optional<Checkpoint::Gas> gas,
                              std::optional<bool> durable) {
  const fs::path file = checkpoint_file();
  // written from views of the System's arrays (checkpoint_data): no copy of the state
  write_checkpoint(file, checkpoint_data(system, run_, gas ? &*gas : nullptr),
                   {options_.overwrite_foreign, durable.value_or(options_.durable)});
  return file;
}

void RunOutput::resume_at(double time) {
  if (vtk_) vtk_->drop_after(time);
}

}  // namespace cgcm::io
