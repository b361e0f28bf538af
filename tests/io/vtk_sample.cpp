// Writes a small VTK series of a real DEM run (3 frames of particles and cell fields,
// with their .pvd indices) plus expected.json holding every value written, for the
// Python readback test (read_vtk.py) to compare against VTK's readers.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "solver/io/coordination.hpp"
#include "solver/io/vtk_series.hpp"
#include "tests/io/sample_system.hpp"

namespace {

using cgcm::Vec3;
namespace fs = std::filesystem;

nlohmann::json vec3s(const std::vector<Vec3>& a, std::size_t n) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) j.push_back({a[i].x, a[i].y, a[i].z});
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: io_vtk_sample OUT_DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::remove_all(dir);
  std::vector<cgcm::dem::PairForce> pairs;
  cgcm::dem::System s = cgcm::io::testing::sample_system(pairs, 5);
  cgcm::io::VtkSeries series(dir, "sample-run");
  cgcm::io::CellGrid g;
  g.n = {2, 2, 2};
  for (std::size_t d = 0; d < 3; ++d) g.spacing[d] = s.box().length[static_cast<int>(d)] / 2.0;
  nlohmann::json expected;
  expected["run_id"] = "sample-run";
  for (int frame = 0; frame < 3; ++frame) {
    for (int k = 0; k < 5; ++k) s.step_and_record(pairs);
    const cgcm::dem::Particles& p = s.particles();
    const std::size_t n = p.n_owned;
    const auto z = cgcm::io::coordination_numbers(pairs, n);
    // solid fraction and mean solid velocity per cell (particle centres binned)
    std::vector<double> phi(g.n_cells(), 0.0), us(3 * g.n_cells(), 0.0), count(g.n_cells(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 x = s.box().wrap(p.x[i]);
      std::size_t c = 0, stride = 1;
      for (int d = 0; d < 3; ++d) {
        const auto du = static_cast<std::size_t>(d);
        const auto ci = std::min(g.n[du] - 1, static_cast<std::size_t>(x[d] / g.spacing[du]));
        c += ci * stride;
        stride *= g.n[du];
      }
      const double r = p.radius[i];
      phi[c] += 4.0 / 3.0 * 3.141592653589793 * r * r * r / (g.spacing[0] * g.spacing[1] * g.spacing[2]);
      for (int d = 0; d < 3; ++d) us[3 * c + static_cast<std::size_t>(d)] += p.v[i][d];
      count[c] += 1.0;
    }
    for (std::size_t c = 0; c < g.n_cells(); ++c)
      for (std::size_t d = 0; d < 3; ++d) us[3 * c + d] = count[c] > 0 ? us[3 * c + d] / count[c] : 0.0;
    const std::vector<cgcm::io::FieldView> fields{{"phi", "1", 1, phi}, {"u_s", "m/s", 3, us}};
    const fs::path pf = series.write_particles(p, z, s.time(), s.steps());
    const fs::path ff = series.write_fields(g, fields, s.time(), s.steps());

    nlohmann::json jp;
    jp["file"] = pf.lexically_relative(dir).generic_string();
    jp["time"] = s.time();
    jp["step"] = s.steps();
    jp["points"] = vec3s(p.x, n);
    jp["id"] = std::vector<std::uint32_t>(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
    jp["material"] = std::vector<std::uint32_t>(p.material.begin(), p.material.begin() + static_cast<std::ptrdiff_t>(n));
    jp["radius"] = std::vector<double>(p.radius.begin(), p.radius.begin() + static_cast<std::ptrdiff_t>(n));
    jp["velocity"] = vec3s(p.v, n);
    jp["angular_velocity"] = vec3s(p.omega, n);
    jp["force"] = vec3s(p.force, n);
    jp["coordination_number"] = z;
    expected["particles"].push_back(jp);

    nlohmann::json jf;
    jf["file"] = ff.lexically_relative(dir).generic_string();
    jf["time"] = s.time();
    jf["cells"] = g.n;
    jf["origin"] = g.origin;
    jf["spacing"] = g.spacing;
    jf["phi"] = phi;
    jf["u_s"] = us;
    expected["fields"].push_back(jf);
  }
  std::ofstream(dir / "expected.json") << expected.dump(1) << '\n';
  std::cout << "wrote " << dir << '\n';
  return 0;
}
