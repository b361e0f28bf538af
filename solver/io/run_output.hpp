#pragma once
// Everything a run writes, in one directory, behind one object (what `cgcm run` uses):
//   DIR/particles.pvd, DIR/fields.pvd, DIR/vtk/...    VTK series for ParaView
//   DIR/hdf5/snapshot_<step>.h5                       HDF5 snapshots for analysis
//   DIR/checkpoint.h5                                 the latest checkpoint (restart)
// The constructor checks, before anything is written, that the directory holds no
// index or checkpoint of another run (unless overwrite_foreign): a run that fails to
// start never damages another run's output.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

#include "solver/dem/pair_force.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/run_info.hpp"
#include "solver/io/vtk_series.hpp"

namespace cgcm::io {

struct OutputOptions {
  bool vtk = true;                 // .vtp/.vti + .pvd
  bool hdf5 = true;                // snapshot_<step>.h5
  bool overwrite_foreign = false;  // replace another run's files
  bool durable = true;             // fsync each file before its rename
};

class RunOutput {
 public:
  RunOutput(std::filesystem::path dir, RunInfo run, OutputOptions options = {});

  struct Written {
    std::optional<std::filesystem::path> particles_vtp, fields_vti, snapshot_h5;
  };
  // A snapshot of `system` right after System::step_and_record(pairs). Cell fields are
  // optional (grid == nullptr: none); they go to the .vti and to the HDF5 /gas group.
  Written snapshot(const dem::System& system, std::span<const dem::PairForce> pairs, const CellGrid* grid = nullptr,
                   std::span<const FieldView> fields = {});
  // Replace DIR/checkpoint.h5 (atomically: the previous one stays valid until then), with
  // the gas state of a gas-coupled run; `durable` overrides OutputOptions::durable (a run
  // fsyncs its final checkpoint, not the one written with every snapshot).
  std::filesystem::path checkpoint(const dem::System& system, std::optional<Checkpoint::Gas> gas = std::nullopt,
                                   std::optional<bool> durable = std::nullopt);
  // A run resumed from a checkpoint at `time`: drop later entries from the VTK indices
  // (their files are rewritten as the run gets there again).
  void resume_at(double time);

  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }
  [[nodiscard]] const RunInfo& run() const noexcept { return run_; }
  [[nodiscard]] std::filesystem::path checkpoint_file() const;
  [[nodiscard]] std::filesystem::path snapshot_file(std::uint64_t step) const;

 private:
  std::filesystem::path dir_;
  RunInfo run_;
  OutputOptions options_;
  std::optional<VtkSeries> vtk_;
};

}  // namespace cgcm::io
