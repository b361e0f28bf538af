// VTK output read back through VTK's own XML readers (the readers ParaView uses): array
// names, sizes and values of the .vtp particles and .vti fields; the .pvd index (atomic
// rewrite, resume, foreign index refused); coordination numbers.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/io/coordination.hpp"
#include "solver/io/error.hpp"
#include "solver/io/pvd_index.hpp"
#include "solver/io/vtk_fields.hpp"
#include "solver/io/vtk_particles.hpp"
#include "solver/io/vtk_series.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Coordination, RecordedPairsAgreeWithTheNeighbourList) {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 20);
  const auto from_pairs = coordination_numbers(pairs, s.particles().n_owned);
  const auto from_list = coordination_numbers(s);
  EXPECT_EQ(from_pairs, from_list);
  std::uint64_t total = 0;
  for (const auto z : from_pairs) total += z;
  std::size_t contacts = 0;
  for (const auto& pf : pairs) contacts += pf.in_contact ? 1u : 0u;
  EXPECT_EQ(total, 2 * contacts);
  EXPECT_GT(contacts, 50u);
}

TEST(VtkParticles, ReadBackWithVtkXmlPolyDataReader) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 20);
  const dem::Particles& p = s.particles();
  const auto z = coordination_numbers(pairs, p.n_owned);
  const fs::path file = dir / "p.vtp";
  write_particles_vtp(file, p, z, {s.time(), s.steps(), "run-A"});
  EXPECT_FALSE(fs::exists(dir / "p.vtp.tmp"));
  const std::string head = slurp(file).substr(0, 2000);
  EXPECT_NE(head.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(head.find("vtkZLibDataCompressor"), std::string::npos);
  EXPECT_EQ(head.find("format=\"ascii\""), std::string::npos);

  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  ASSERT_EQ(r->GetErrorCode(), 0);
  vtkPolyData* out = r->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(p.n_owned));  // no ghosts
  EXPECT_EQ(out->GetNumberOfVerts(), static_cast<vtkIdType>(p.n_owned));
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkPointData* pd = out->GetPointData();
  for (const char* name : {"id", "radius", "velocity", "angular_velocity", "force", "coordination_number", "material"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
  EXPECT_EQ(pd->GetArray("radius")->GetNumberOfComponents(), 1);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    double x[3];
    out->GetPoint(k, x);
    EXPECT_EQ(x[0], p.x[i].x);
    EXPECT_EQ(x[2], p.x[i].z);
    EXPECT_EQ(pd->GetArray("id")->GetTuple1(k), p.id[i]);
    EXPECT_EQ(pd->GetArray("radius")->GetTuple1(k), p.radius[i]);
    EXPECT_EQ(pd->GetArray("material")->GetTuple1(k), p.material[i]);
    EXPECT_EQ(pd->GetArray("coordination_number")->GetTuple1(k), z[i]);
    EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, 1), p.v[i].y);
    EXPECT_EQ(pd->GetArray("angular_velocity")->GetComponent(k, 2), p.omega[i].z);
    EXPECT_EQ(pd->GetArray("force")->GetComponent(k, 0), p.force[i].x);
  }
  vtkFieldData* fd = out->GetFieldData();
  ASSERT_NE(fd->GetArray("TimeValue"), nullptr);
  EXPECT_EQ(fd->GetArray("TimeValue")->GetTuple1(0), s.time());
  EXPECT_EQ(vtk_file_run_id(file).value_or(""), "run-A");
}

TEST(VtkParticles, WrongCoordinationLengthIsRefused) {
  const fs::path dir = testing::scratch_dir();
  const dem::Particles p = testing::sample_particles();
  std::vector<std::uint32_t> z(p.n_owned - 1, 0);
  EXPECT_THROW(write_particles_vtp(dir / "p.vtp", p, z, {}), IoError);
  EXPECT_FALSE(fs::exists(dir / "p.vtp"));
}

TEST(VtkFields, ReadBackWithVtkXmlImageDataReader) {
  const fs::path dir = testing::scratch_dir();
  CellGrid g;
  g.n = {4, 3, 2};
  g.origin = {1.0, 2.0, 3.0};
  g.spacing = {0.5, 0.25, 0.125};
  const std::size_t nc = g.n_cells();
  std::vector<double> phi(nc), ug(3 * nc);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 2; ++k) {
        const std::size_t c = i + 4 * (j + 3 * k);
        phi[c] = 0.1 * static_cast<double>(i) + 0.01 * static_cast<double>(j) + 0.001 * static_cast<double>(k);
        for (std::size_t d = 0; d < 3; ++d) ug[3 * c + d] = static_cast<double>(c) + 0.1 * static_cast<double>(d);
      }
  const std::vector<FieldView> fields{{"phi", "1", 1, phi}, {"u_g", "m/s", 3, ug}};
  const fs::path file = dir / "f.vti";
  write_fields_vti(file, g, fields, {0.5, 10, "run-A"});
  vtkNew<vtkXMLImageDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  ASSERT_EQ(r->GetErrorCode(), 0);
  vtkImageData* img = r->GetOutput();
  EXPECT_EQ(img->GetNumberOfCells(), static_cast<vtkIdType>(nc));
  double o[3], sp[3];
  img->GetOrigin(o);
  img->GetSpacing(sp);
  EXPECT_EQ(o[1], 2.0);
  EXPECT_EQ(sp[2], 0.125);
  vtkDataArray* a = img->GetCellData()->GetArray("phi");
  vtkDataArray* u = img->GetCellData()->GetArray("u_g");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->GetNumberOfComponents(), 3);
  // VTK's cell id of (i, j, k) is the same x-fastest index
  const int ijk[3] = {3, 1, 1};
  const vtkIdType cid = img->ComputeCellId(const_cast<int*>(ijk));
  EXPECT_EQ(cid, 3 + 4 * (1 + 3 * 1));
  EXPECT_EQ(a->GetTuple1(cid), phi[static_cast<std::size_t>(cid)]);
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(nc); ++c) {
    EXPECT_EQ(a->GetTuple1(c), phi[static_cast<std::size_t>(c)]);
    EXPECT_EQ(u->GetComponent(c, 2), ug[3 * static_cast<std::size_t>(c) + 2]);
  }
}

TEST(VtkFields, FieldsThatDoNotFitTheGridAreRefused) {
  const fs::path dir = testing::scratch_dir();
  CellGrid g;
  g.n = {2, 2, 2};
  std::vector<double> v(7);
  EXPECT_THROW(write_fields_vti(dir / "f.vti", g, std::vector<FieldView>{{"phi", "1", 1, v}}, {}), std::invalid_argument);
  std::vector<double> w(16);
  EXPECT_THROW(write_fields_vti(dir / "f.vti", g, std::vector<FieldView>{{"tau", "Pa", 2, w}}, {}), std::invalid_argument);
  std::vector<double> s(8);
  EXPECT_THROW(write_fields_vti(dir / "f.vti", g, std::vector<FieldView>{{"a", "", 1, s}, {"a", "", 1, s}}, {}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "f.vti"));
}

TEST(PvdIndex, WrittenAfterEveryFileAndResumable) {
  const fs::path dir = testing::scratch_dir();
  const fs::path pvd = dir / "series.pvd";
  {
    PvdIndex idx(pvd, "run-A");
    EXPECT_FALSE(fs::exists(pvd));
    idx.add(0.1, dir / "vtk" / "a_1.vtp");
    ASSERT_TRUE(fs::exists(pvd));
    EXPECT_EQ(PvdIndex::read(pvd).entries.size(), 1u);  // readable after every add
    idx.add(0.30000000000000004, dir / "vtk" / "a_3.vtp");
    idx.add(0.2, dir / "vtk" / "a_2.vtp");
    EXPECT_FALSE(fs::exists(dir / "series.pvd.tmp"));
  }
  const PvdIndex::Parsed parsed = PvdIndex::read(pvd);
  EXPECT_EQ(parsed.run_id.value_or(""), "run-A");
  ASSERT_EQ(parsed.entries.size(), 3u);
  EXPECT_EQ(parsed.entries[0].file, "vtk/a_1.vtp");  // relative, sorted by time
  EXPECT_EQ(parsed.entries[1].time, 0.2);
  EXPECT_EQ(parsed.entries[2].time, 0.30000000000000004);  // times round-trip exactly
  // the same run reopens it (resume) and drops what lies after the checkpoint
  PvdIndex again(pvd, "run-A");
  EXPECT_EQ(again.entries().size(), 3u);
  EXPECT_TRUE(again.contains(dir / "vtk" / "a_2.vtp"));
  again.drop_after(0.2);
  EXPECT_EQ(PvdIndex::read(pvd).entries.size(), 2u);
  // another run does not take it over unless asked
  EXPECT_THROW(PvdIndex(pvd, "run-B"), IoError);
  PvdIndex taken(pvd, "run-B", true);
  EXPECT_TRUE(taken.entries().empty());
  // a file that is not an index is refused too
  std::ofstream(dir / "junk.pvd") << "hello";
  EXPECT_THROW(PvdIndex(dir / "junk.pvd", "run-A"), IoError);
}

TEST(VtkSeries, WritesDataAndIndicesAndGuardsOtherRuns) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  dem::System s = testing::sample_system(pairs, 2);
  CellGrid g;
  g.n = {2, 2, 2};
  g.spacing = {s.box().length.x / 2, s.box().length.y / 2, s.box().length.z / 2};
  std::vector<double> phi(8, 0.5);
  const std::vector<FieldView> fields{{"phi", "1", 1, phi}};
  {
    VtkSeries series(dir, "run-A");
    for (int k = 0; k < 3; ++k) {
      s.step_and_record(pairs);
      series.write_particles(s.particles(), coordination_numbers(pairs, s.particles().n_owned), s.time(), s.steps());
      series.write_fields(g, fields, s.time(), s.steps());
    }
    EXPECT_EQ(series.particle_index().entries().size(), 3u);
    EXPECT_EQ(series.field_index().entries().size(), 3u);
  }
  EXPECT_TRUE(fs::exists(dir / "particles.pvd"));
  EXPECT_TRUE(fs::exists(dir / "fields.pvd"));
  EXPECT_TRUE(fs::exists(dir / "vtk" / "particles_000000000005.vtp"));
  EXPECT_EQ(PvdIndex::read(dir / "fields.pvd").entries.back().file, "vtk/fields_000000000005.vti");
  // a resumed run of run-A rewrites its own files
  {
    VtkSeries series(dir, "run-A");
    series.drop_after(s.time() - 0.5 * s.dt());
    EXPECT_EQ(series.particle_index().entries().size(), 2u);
    series.write_fields(g, fields, s.time(), s.steps());
  }
  // run-B may not touch them
  EXPECT_THROW(VtkSeries(dir, "run-B"), IoError);
  // nor an unlisted data file of run-A (e.g. one written just before a crash)
  fs::remove(dir / "particles.pvd");
  fs::remove(dir / "fields.pvd");
  VtkSeries b(dir, "run-B");
  EXPECT_THROW(b.write_fields(g, fields, s.time(), s.steps()), IoError);
  VtkSeries a(dir, "run-A");
  EXPECT_NO_THROW(a.write_fields(g, fields, s.time(), s.steps()));  // its own, found by the run_id inside
  VtkSeries forced(dir, "run-B", true);
  EXPECT_NO_THROW(forced.write_fields(g, fields, s.time(), s.steps()));
  EXPECT_EQ(vtk_file_run_id(forced.field_file(s.steps())).value_or(""), "run-B");
}

}  // namespace
}  // namespace cgcm::io
