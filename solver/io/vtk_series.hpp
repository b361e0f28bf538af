#pragma once
// The VTK output of one run in a directory:
//   DIR/particles.pvd, DIR/fields.pvd               collection indices (open these in ParaView)
//   DIR/vtk/particles_<step>.vtp, DIR/vtk/fields_<step>.vti   one data file per snapshot
// (a decomposed run lists .pvtp / .pvti summaries of its pieces instead:
// solver/parallel/parallel_vtk.hpp, through check_may_write_* and list_*).
// Each data file is written atomically and then listed in its index (index rewritten
// atomically). A file already there is replaced only if it belongs to this run (listed in
// this run's index, or carrying this run's id); another run's files are refused unless
// overwrite_foreign.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "solver/dem/particles.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/pvd_index.hpp"

namespace cgcm::io {

class VtkSeries {
 public:
  VtkSeries(std::filesystem::path dir, std::string run_id, bool overwrite_foreign = false, bool durable = true);

  // Returns the data file written.
  std::filesystem::path write_particles(const dem::Particles& particles, std::span<const std::uint32_t> coordination,
                                        double time, std::uint64_t step);
  std::filesystem::path write_fields(const CellGrid& grid, std::span<const FieldView> fields, double time,
                                     std::uint64_t step);
  // A resumed run: forget (in both indices) the snapshots later than `time`.
  void drop_after(double time);

  [[nodiscard]] const PvdIndex& particle_index() const noexcept { return particles_; }
  [[nodiscard]] const PvdIndex& field_index() const noexcept { return fields_; }
  // summary: the .pvtp / .pvti of a decomposed run's pieces, whose folder has the same stem.
  [[nodiscard]] std::filesystem::path particle_file(std::uint64_t step, bool summary = false) const;
  [[nodiscard]] std::filesystem::path field_file(std::uint64_t step, bool summary = false) const;

  // For a data file written by other means (a decomposed run's summary): the refusal of
  // write_* before writing it (throws IoError), then listing it in its index.
  void check_may_write_particles(const std::filesystem::path& file) const { check_may_write(particles_, file); }
  void check_may_write_fields(const std::filesystem::path& file) const { check_may_write(fields_, file); }
  void list_particles(double time, const std::filesystem::path& file) { particles_.add(time, file); }
  void list_fields(double time, const std::filesystem::path& file) { fields_.add(time, file); }

 private:
  void check_may_write(const PvdIndex& index, const std::filesystem::path& file) const;
  std::filesystem::path dir_;
  std::string run_id_;
  bool overwrite_foreign_ = false, durable_ = true;
  PvdIndex particles_, fields_;
};

}  // namespace cgcm::io
