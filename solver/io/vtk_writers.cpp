// VTK XML writers (.vtp particles, .vti cell fields) and the run_id probe.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPImageDataReader.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLReader.h>
#include <vtkXMLWriter.h>

#include <string>

#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"
#include "solver/io/vtk_detail.hpp"
#include "solver/io/vtk_fields.hpp"
#include "solver/io/vtk_particles.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

namespace {

void add_frame(vtkFieldData* fd, const VtkFrame& frame) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->InsertNextValue(frame.time);
  fd->AddArray(t);
  vtkNew<vtkTypeUInt64Array> s;
  s->SetName("step");
  s->InsertNextValue(frame.step);
  fd->AddArray(s);
  vtkNew<vtkStringArray> r;
  r->SetName("run_id");
  r->InsertNextValue(frame.run_id);
  fd->AddArray(r);
}

vtkSmartPointer<vtkDoubleArray> vec3_array(const char* name, const std::vector<cgcm::Vec3>& a, std::size_t n) {
  auto arr = vtkSmartPointer<vtkDoubleArray>::New();
  arr->SetName(name);
  arr->SetNumberOfComponents(3);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
  double* out = arr->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i) {
    out[3 * i] = a[i].x;
    out[3 * i + 1] = a[i].y;
    out[3 * i + 2] = a[i].z;
  }
  return arr;
}

}  // namespace

namespace vtk_detail {

// Binary appended (raw, not base64), zlib, 64-bit block headers (files > 4 GiB).
void configure(vtkXMLWriter* w) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(1);  // doubles compress little: level 5 (the default) costs ~2x the time for a few %
  w->SetHeaderTypeToUInt64();
}

void run_writer(vtkXMLWriter* w, const fs::path& tmp, const fs::path& final) {
  w->SetFileName(tmp.c_str());
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw IoError(final, "", "VTK writer failed (error code " + std::to_string(w->GetErrorCode()) + ")");
}

vtkSmartPointer<vtkPolyData> particles_polydata(const fs::path& file, const dem::Particles& p,
                                                std::span<const std::uint32_t> coordination, const VtkFrame& frame) {
  const std::size_t n = p.n_owned;
  if (coordination.size() != n)
    throw IoError(file, "coordination_number",
                  std::to_string(coordination.size()) + " values for " + std::to_string(n) + " owned particles");
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) pts->SetPoint(static_cast<vtkIdType>(i), p.x[i].x, p.x[i].y, p.x[i].z);

  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(n + 1));
  conn->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i <= n; ++i) offsets->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  for (std::size_t i = 0; i < n; ++i) conn->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, conn);

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  vtkPointData* pd = poly->GetPointData();

  vtkNew<vtkTypeUInt32Array> id, material, z;
  id->SetName("id");
  material->SetName("material");
  z->SetName("coordination_number");
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (auto* a : {id.Get(), material.Get(), z.Get()}) a->SetNumberOfValues(static_cast<vtkIdType>(n));
  radius->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    id->SetValue(k, p.id[i]);
    material->SetValue(k, p.material[i]);
    z->SetValue(k, coordination[i]);
    radius->SetValue(k, p.radius[i]);
  }
  pd->AddArray(id);
  pd->AddArray(radius);
  pd->AddArray(vec3_array("velocity", p.v, n));
  pd->AddArray(vec3_array("angular_velocity", p.omega, n));
  pd->AddArray(vec3_array("force", p.force, n));
  pd->AddArray(z);
  pd->AddArray(material);
  pd->SetActiveScalars("radius");
  pd->SetActiveVectors("velocity");
  add_frame(poly->GetFieldData(), frame);
  return poly;
}

vtkSmartPointer<vtkImageData> fields_imagedata(const CellGrid& grid, const std::array<std::size_t, 3>& first,
                                               std::span<const FieldView> fields, const VtkFrame& frame) {
  validate_fields(grid, fields);
  auto img = vtkSmartPointer<vtkImageData>::New();
  int extent[6];
  for (int d = 0; d < 3; ++d) {
    extent[2 * d] = static_cast<int>(first[d]);
    extent[2 * d + 1] = static_cast<int>(first[d] + grid.n[d]);
  }
  img->SetExtent(extent);
  img->SetOrigin(grid.origin[0], grid.origin[1], grid.origin[2]);
  img->SetSpacing(grid.spacing[0], grid.spacing[1], grid.spacing[2]);
  vtkCellData* cd = img->GetCellData();
  for (const FieldView& f : fields) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(grid.n_cells()));
    std::copy(f.values.begin(), f.values.end(), a->GetPointer(0));
    cd->AddArray(a);
  }
  if (!fields.empty()) cd->SetActiveScalars(fields.front().name.c_str());
  add_frame(img->GetFieldData(), frame);
  return img;
}

}  // namespace vtk_detail

void write_particles_vtp(const fs::path& file, const dem::Particles& p, std::span<const std::uint32_t> coordination,
                         const VtkFrame& frame, bool durable) {
  const auto poly = vtk_detail::particles_polydata(file, p, coordination, frame);
  write_atomically(file, [&](const fs::path& tmp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    vtk_detail::configure(w);
    w->SetInputData(poly);
    vtk_detail::run_writer(w, tmp, file);
  }, durable);
}

void write_fields_vti(const fs::path& file, const CellGrid& grid, std::span<const FieldView> fields,
                      const VtkFrame& frame, bool durable) {
  const auto img = vtk_detail::fields_imagedata(grid, {0, 0, 0}, fields, frame);
  write_atomically(file, [&](const fs::path& tmp) {
    vtkNew<vtkXMLImageDataWriter> w;
    vtk_detail::configure(w);
    w->SetInputData(img);
    vtk_detail::run_writer(w, tmp, file);
  }, durable);
}

std::optional<std::string> vtk_file_run_id(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  vtkDataObject* out = nullptr;
  vtkNew<vtkXMLPolyDataReader> pr;
  vtkNew<vtkXMLImageDataReader> ir;
  vtkNew<vtkXMLPPolyDataReader> ppr;  // a decomposed run's summaries: the frame of their pieces
  vtkNew<vtkXMLPImageDataReader> pir;
  const std::string ext = file.extension().string();
  vtkXMLReader* r = nullptr;
  if (ext == ".vtp") r = pr;
  else if (ext == ".vti") r = ir;
  else if (ext == ".pvtp") r = ppr;
  else if (ext == ".pvti") r = pir;
  else return std::nullopt;
  if (r->CanReadFile(file.c_str()) == 0) return std::nullopt;
  r->SetFileName(file.c_str());
  r->Update();
  if (r->GetErrorCode() != 0) return std::nullopt;
  out = r->GetOutputDataObject(0);
  if (out == nullptr || out->GetFieldData() == nullptr) return std::nullopt;
  auto* a = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("run_id"));
  if (a == nullptr || a->GetNumberOfValues() < 1) return std::nullopt;
  return a->GetValue(0);
}

}  // namespace cgcm::io
