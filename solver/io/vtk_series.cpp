#include "solver/io/vtk_series.hpp"

#include <cstdio>

#include "solver/io/error.hpp"
#include "solver/io/vtk_fields.hpp"
#include "solver/io/vtk_particles.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

namespace {
std::string step_name(const char* stem, std::uint64_t step, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%012llu%s", stem, static_cast<unsigned long long>(step), ext);
  return buf;
}
}  // namespace

VtkSeries::VtkSeries(fs::path dir, std::string run_id, bool overwrite_foreign, bool durable)
    : dir_(std::move(dir)),
      run_id_(std::move(run_id)),
      overwrite_foreign_(overwrite_foreign),
      durable_(durable),
      particles_(dir_ / "particles.pvd", run_id_, overwrite_foreign, durable),
      fields_(dir_ / "fields.pvd", run_id_, overwrite_foreign, durable) {}

fs::path VtkSeries::particle_file(std::uint64_t step, bool summary) const {
  return dir_ / "vtk" / step_name("particles", step, summary ? ".pvtp" : ".vtp");
}
fs::path VtkSeries::field_file(std::uint64_t step, bool summary) const {
  return dir_ / "vtk" / step_name("fields", step, summary ? ".pvti" : ".vti");
}

void VtkSeries::check_may_write(const PvdIndex& index, const fs::path& file) const {
  std::error_code ec;
  if (overwrite_foreign_ || !fs::exists(file, ec) || index.contains(file)) return;
  const auto owner = vtk_file_run_id(file);  // e.g. written by this run just before a crash
  if (owner && *owner == run_id_) return;
  throw IoError(file, "", "refusing to overwrite: " +
                              (owner ? "it belongs to run " + *owner : std::string("it is not a file of a cgcm run")) +
                              "; this run is " + run_id_ + " (allow overwriting to replace it)");
}

fs::path VtkSeries::write_particles(const dem::Particles& particles, std::span<const std::uint32_t> coordination,
                                    double time, std::uint64_t step) {
  const fs::path file = particle_file(step);
  check_may_write(particles_, file);
  write_particles_vtp(file, particles, coordination, VtkFrame{time, step, run_id_}, durable_);
  particles_.add(time, file);
  return file;
}

fs::path VtkSeries::write_fields(const CellGrid& grid, std::span<const FieldView> fields, double time,
                                 std::uint64_t step) {
  const fs::path file = field_file(step);
  check_may_write(fields_, file);
  write_fields_vti(file, grid, fields, VtkFrame{time, step, run_id_}, durable_);
  fields_.add(time, file);
  return file;
}

void VtkSeries::drop_after(double time) {
  particles_.drop_after(time);
  fields_.drop_after(time);
}

}  // namespace cgcm::io
