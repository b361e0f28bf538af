#include "solver/parallel/parallel_vtk.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"
#include "solver/io/vtk_detail.hpp"
#include "solver/parallel/parallel_io.hpp"

namespace cgcm::parallel {

namespace fs = std::filesystem;

namespace {

// The summary of pieces the processes wrote themselves: VTK's parallel PolyData writer
// (its PPointData / PPoints / Piece layout) with the piece step left out. Without a
// vtkMultiProcessController it would list only the pieces this process wrote, and with one
// a failed piece on one process would leave the others waiting in its reduction.
class PolySummaryWriter : public vtkXMLPPolyDataWriter {
 public:
  static PolySummaryWriter* New();
  vtkTypeMacro(PolySummaryWriter, vtkXMLPPolyDataWriter)
  PolySummaryWriter(const PolySummaryWriter&) = delete;
  void operator=(const PolySummaryWriter&) = delete;

 protected:
  PolySummaryWriter() = default;
  ~PolySummaryWriter() override = default;
  int WritePieceInternal() override {
    for (int k = 0; k < this->NumberOfPieces; ++k) this->PieceWrittenFlags[k] = 1;
    return 1;
  }
};
vtkStandardNewMacro(PolySummaryWriter);

// `summary`'s piece folder and the file of piece k: vtkXMLPDataObjectWriter's names with
// UseSubdirectory (STEM/STEM_k.EXT beside STEM.pEXT).
fs::path piece_dir(const fs::path& summary) { return summary.parent_path() / summary.stem(); }
fs::path piece_file(const fs::path& summary, int k, const char* ext) {
  const std::string stem = summary.stem().string();
  return piece_dir(summary) / (stem + "_" + std::to_string(k) + ext);
}
std::string piece_source(const fs::path& summary, int k, const char* ext) {
  const std::string stem = summary.stem().string();
  return stem + "/" + stem + "_" + std::to_string(k) + ext;
}

std::string g17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Before the pieces: the summary may be (re)written, and an earlier attempt's pieces (maybe
// of more processes) go, so the folder holds this snapshot's pieces only.
void prepare(const Decomposition& dec, const fs::path& summary, const std::function<void()>& check) {
  all_or_none(dec.comm(), [&] {
    if (dec.rank() != 0) return;
    check();
    std::error_code ec;
    fs::remove_all(piece_dir(summary), ec);
    if (ec) throw io::IoError(piece_dir(summary), "", "cannot remove the earlier pieces: " + ec.message());
    fs::create_directories(piece_dir(summary));
  });
}

}  // namespace

VtkSeries::VtkSeries(const Decomposition& dec, fs::path dir, std::string run_id, bool overwrite_foreign)
    : dec_(dec), run_id_(run_id), index_([&] {
        std::optional<io::VtkSeries> s;
        all_or_none(dec.comm(), [&] { s.emplace(dir, run_id, overwrite_foreign, /*durable=*/false); });
        return std::move(*s);
      }()) {}

fs::path VtkSeries::write_particles(const dem::Particles& particles, std::span<const std::uint32_t> coordination,
                                    double time, std::uint64_t step) {
  const fs::path summary = index_.particle_file(step, /*summary=*/true);
  prepare(dec_, summary, [&] { index_.check_may_write_particles(summary); });
  const io::VtkFrame frame{time, step, run_id_};
  vtkSmartPointer<vtkPolyData> poly;
  all_or_none(dec_.comm(), [&] {
    const fs::path piece = piece_file(summary, dec_.rank(), ".vtp");
    poly = io::vtk_detail::particles_polydata(piece, particles, coordination, frame);
    io::write_atomically(piece, [&](const fs::path& tmp) {
      vtkNew<vtkXMLPolyDataWriter> w;
      io::vtk_detail::configure(w);
      w->SetInputData(poly);
      io::vtk_detail::run_writer(w, tmp, piece);
    }, /*durable=*/false);
  });
  all_or_none(dec_.comm(), [&] {
    if (dec_.rank() != 0) return;
    // rank 0's piece gives the arrays' names and types, every piece's (one list)
    vtkNew<PolySummaryWriter> w;
    io::vtk_detail::configure(w);
    w->SetController(nullptr);
    w->SetNumberOfPieces(dec_.size());
    w->SetStartPiece(0);
    w->SetEndPiece(0);
    w->SetUseSubdirectory(true);
    w->SetInputData(poly);
    w->SetFileName(summary.c_str());
    w->WriteToOutputStringOn();
    if (w->Write() != 1 || w->GetErrorCode() != 0)
      throw io::IoError(summary, "", "VTK writer failed (error code " + std::to_string(w->GetErrorCode()) + ")");
    const std::string text = w->GetOutputString();
    io::write_atomically(summary, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      out << text;
      if (!out.flush()) throw io::IoError(summary, "", "write failed");
    }, /*durable=*/false);
    index_.list_particles(time, summary);
  });
  return summary;
}

fs::path VtkSeries::write_fields(const std::array<std::size_t, 3>& whole, const io::CellGrid& block,
                                 const std::array<std::size_t, 3>& first, std::span<const io::FieldView> fields,
                                 double time, std::uint64_t step) {
  const fs::path summary = index_.field_file(step, /*summary=*/true);
  prepare(dec_, summary, [&] { index_.check_may_write_fields(summary); });
  const io::VtkFrame frame{time, step, run_id_};
  all_or_none(dec_.comm(), [&] {
    const fs::path piece = piece_file(summary, dec_.rank(), ".vti");
    const auto img = io::vtk_detail::fields_imagedata(block, first, fields, frame);
    io::write_atomically(piece, [&](const fs::path& tmp) {
      vtkNew<vtkXMLImageDataWriter> w;
      io::vtk_detail::configure(w);
      w->SetInputData(img);
      io::vtk_detail::run_writer(w, tmp, piece);
    }, /*durable=*/false);
  });
  // every block's point extent on rank 0
  std::array<int, 6> extent{};
  for (int d = 0; d < 3; ++d) {
    extent[2 * d] = static_cast<int>(first[d]);
    extent[2 * d + 1] = static_cast<int>(first[d] + block.n[d]);
  }
  std::vector<int> extents(dec_.rank() == 0 ? 6 * static_cast<std::size_t>(dec_.size()) : 0);
  MPI_Gather(extent.data(), 6, MPI_INT, extents.data(), 6, MPI_INT, 0, dec_.comm());
  // The summary by hand: VTK's vtkXMLPImageDataWriter takes the WholeExtent from the
  // pipeline (a process's own block when the data are set directly) and the piece extents
  // from what it wrote itself or gathered through a controller, in private members.
  all_or_none(dec_.comm(), [&] {
    if (dec_.rank() != 0) return;
    std::ostringstream s;
    s << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PImageData WholeExtent=\"0 " << whole[0] << " 0 " << whole[1] << " 0 " << whole[2]
      << "\" GhostLevel=\"0\" Origin=\"" << g17(block.origin[0]) << " " << g17(block.origin[1]) << " "
      << g17(block.origin[2]) << "\" Spacing=\"" << g17(block.spacing[0]) << " " << g17(block.spacing[1]) << " "
      << g17(block.spacing[2]) << "\">\n";
    s << "    <PCellData" << (fields.empty() ? std::string() : " Scalars=\"" + fields.front().name + "\"") << ">\n";
    for (const io::FieldView& f : fields) {
      s << "      <PDataArray type=\"Float64\" Name=\"" << f.name << "\"";
      if (f.components != 1) s << " NumberOfComponents=\"" << f.components << "\"";
      s << "/>\n";
    }
    s << "    </PCellData>\n";
    for (int k = 0; k < dec_.size(); ++k) {
      s << "    <Piece Extent=\"";
      for (int e = 0; e < 6; ++e) s << (e ? " " : "") << extents[6 * static_cast<std::size_t>(k) + e];
      s << "\" Source=\"" << piece_source(summary, k, ".vti") << "\"/>\n";
    }
    s << "  </PImageData>\n</VTKFile>\n";
    const std::string text = s.str();
    io::write_atomically(summary, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      out << text;
      if (!out.flush()) throw io::IoError(summary, "", "write failed");
    }, /*durable=*/false);
    index_.list_fields(time, summary);
  });
  return summary;
}

void VtkSeries::drop_after(double time) {
  all_or_none(dec_.comm(), [&] {
    if (dec_.rank() == 0) index_.drop_after(time);
  });
}

}  // namespace cgcm::parallel
