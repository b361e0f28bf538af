#pragma once
// The VTK series of a decomposed run, which ParaView opens as one dataset like a serial
// run's (io::VtkSeries): the same indices and the same arrays, each snapshot a summary
// file over one piece per process:
//   DIR/particles.pvd, DIR/fields.pvd            the indices (io::PvdIndex, rank 0)
//   DIR/vtk/particles_<step>.pvtp                VTK's parallel PolyData summary
//   DIR/vtk/particles_<step>/particles_<step>_<rank>.vtp   each process's owned particles
//   DIR/vtk/fields_<step>.pvti                   parallel ImageData summary: WholeExtent the
//                                                whole grid, one Extent per process's block
//   DIR/vtk/fields_<step>/fields_<step>_<rank>.vti         each process's block of cells
// The pieces are built by the serial writers' code (io::vtk_detail: one list of arrays)
// and written atomically, then rank 0 writes the summary atomically and lists it in its
// index: a summary is in place only once all its pieces are. The pieces' names are those
// VTK's parallel writers give (vtkXMLPDataObjectWriter with UseSubdirectory).
// Every member is collective over the Decomposition's communicator; a failure on any
// process throws the same exception on every process (parallel::all_or_none).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "solver/dem/particles.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/vtk_series.hpp"
#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

class VtkSeries {
 public:
  // Loads the indices of run `run_id` in dir on every process (an existing one of another
  // run throws IoError unless overwrite_foreign); only rank 0 ever writes them.
  VtkSeries(const Decomposition& dec, std::filesystem::path dir, std::string run_id, bool overwrite_foreign = false);

  // This process's owned particles and their coordination numbers (the global ones:
  // io::coordination_numbers over the halo). Returns the summary written.
  std::filesystem::path write_particles(const dem::Particles& particles, std::span<const std::uint32_t> coordination,
                                        double time, std::uint64_t step);
  // This process's block: cells [first, first + block.n) of the whole grid (block.origin and
  // block.spacing the whole grid's), the fields x-fastest over the block; every process
  // gives the same fields and `whole`.
  std::filesystem::path write_fields(const std::array<std::size_t, 3>& whole, const io::CellGrid& block,
                                     const std::array<std::size_t, 3>& first, std::span<const io::FieldView> fields,
                                     double time, std::uint64_t step);
  // A resumed run: forget the snapshots later than `time` in both indices.
  void drop_after(double time);

  [[nodiscard]] const io::VtkSeries& index() const noexcept { return index_; }

 private:
  const Decomposition& dec_;
  std::string run_id_;
  io::VtkSeries index_;  // names, ownership checks and the indices (written by rank 0 only)
};

}  // namespace cgcm::parallel
