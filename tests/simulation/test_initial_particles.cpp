// Initial particles: the target phi is met without overlaps, velocities have the asked
// rms and zero total momentum, the dense start relaxes, lists are read with clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <utility>

#include "solver/simulation/initial_particles.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cs = cgcm::scene;
namespace sim = cgcm::simulation;

namespace {

cs::Scene scene(const std::string& kind, double phi, double rms = 0.1) {
  return cs::parse_scene(R"(
[domain]
size = [12, 12, 12]
[material]
d = 1e-4
[initial]
kind = ")" + kind + R"("
phi = )" + std::to_string(phi) +
                             R"(
speed_rms = )" + std::to_string(rms) +
                             R"(
[run]
duration = 1e-3
unit = "s"
)",
                         "t.toml");
}

double solid_fraction(const cgcm::dem::Particles& p, const cs::Scene& s) {
  double v = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) v += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  return v / (s.domain.size[0] * s.domain.size[1] * s.domain.size[2]);
}

double max_overlap(const cgcm::dem::Particles& p, const cs::Scene& s) {
  double worst = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::size_t j = i + 1; j < p.n_owned; ++j) {
      double r2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        double dx = p.x[i][k] - p.x[j][k];
        dx -= s.domain.size[static_cast<std::size_t>(k)] *
              std::nearbyint(dx / s.domain.size[static_cast<std::size_t>(k)]);
        r2 += dx * dx;
      }
      worst = std::max(worst, (p.radius[i] + p.radius[j] - std::sqrt(r2)) / (p.radius[i] + p.radius[j]));
    }
  return worst;
}

TEST(InitialParticles, RandomMeetsPhiWithoutOverlap) {
  const auto s = scene("random", 0.3);
  const auto p = sim::make_initial_particles(s);
  EXPECT_NEAR(solid_fraction(p, s), 0.3, 0.3 / static_cast<double>(p.n_owned));
  EXPECT_LE(max_overlap(p, s), 0.0);
}

TEST(InitialParticles, LatticeMeetsPhiWithoutOverlap) {
  const auto s = scene("lattice", 0.5);  // 12^3 sites at exactly 1 d: touching, not overlapping
  const auto p = sim::make_initial_particles(s);
  EXPECT_NEAR(solid_fraction(p, s), 0.5, 0.5 / static_cast<double>(p.n_owned));
  EXPECT_LE(max_overlap(p, s), 1e-12);
  const auto s2 = scene("lattice", 0.4);
  const auto p2 = sim::make_initial_particles(s2);
  EXPECT_LE(max_overlap(p2, s2), 0.0);
}

TEST(InitialParticles, VelocitiesHaveTheRmsAndNoNetMomentum) {
  const auto s = scene("random", 0.2, 0.2);
  const auto p = sim::make_initial_particles(s);
  double sum2 = 0.0, px = 0.0, py = 0.0, pz = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    sum2 += p.v[i][0] * p.v[i][0] + p.v[i][1] * p.v[i][1] + p.v[i][2] * p.v[i][2];
    px += p.v[i][0];
    py += p.v[i][1];
    pz += p.v[i][2];
  }
  const double n = static_cast<double>(p.n_owned);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.2 * 3.0 / std::sqrt(n));  // sampling error ~ 1/sqrt(N)
  EXPECT_NEAR(px, 0.0, 1e-12);
  EXPECT_NEAR(py, 0.0, 1e-12);
  EXPECT_NEAR(pz, 0.0, 1e-12);
}

TEST(InitialParticles, DeterministicInTheSeed) {
  const auto a = sim::make_initial_particles(scene("random", 0.2));
  const auto b = sim::make_initial_particles(scene("random", 0.2));
  ASSERT_EQ(a.n_owned, b.n_owned);
  for (std::size_t i = 0; i < a.n_owned; ++i) EXPECT_EQ(a.x[i][0], b.x[i][0]);
}

TEST(InitialParticles, DenseStartRelaxesToSmallOverlaps) {
  const auto s = scene("random_dense", 0.58, 0.0);
  auto sys = sim::build_system(s);
  EXPECT_LT(sys.max_overlap_fraction(), 0.0051);
  EXPECT_NEAR(solid_fraction(sys.particles(), s), 0.58, 0.01);
}

// The documented limit of kind = "random_dense" is reached, not only accepted.
TEST(InitialParticles, DenseStartReachesItsDocumentedLimit) {
  const auto s = scene("random_dense", 0.62, 0.0);
  auto sys = sim::build_system(s);
  EXPECT_LT(sys.max_overlap_fraction(), sim::kRelaxTolerance + 1e-4);
  EXPECT_NEAR(solid_fraction(sys.particles(), s), 0.62, 0.01);
}

TEST(InitialParticles, ParticleListFile) {
  const auto dir = std::filesystem::temp_directory_path() / "cgcm_scene_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "list.csv");
    f << "x,y,z,r,vx,vy,vz\n1e-4,1e-4,1e-4,5e-5,0.1,0,0\n5e-4,5e-4,5e-4,5e-5,-0.1,0,0\n";
    std::ofstream g(dir / "bad.csv");
    g << "1e-4,1e-4,1e-4,5e-5\n1e-4,abc,1e-4,5e-5\n";
  }
  const std::string text =
      "[domain]\nsize=[12,12,12]\n[material]\nd=1e-4\n[initial]\nkind=\"file\"\nfile=\"list.csv\"\n"
      "[run]\nduration=1e-3\n";
  const auto s = cs::parse_scene(text, (dir / "s.toml").string());
  const auto p = sim::make_initial_particles(s);
  ASSERT_EQ(p.n_owned, 2u);
  EXPECT_DOUBLE_EQ(p.v[1][0], -0.1);
  std::string t2 = text;
  t2.replace(t2.find("list.csv"), 8, "bad.csv");
  try {
    (void)sim::make_initial_particles(cs::parse_scene(t2, (dir / "s.toml").string()));
    FAIL();
  } catch (const cs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2: 'abc' is not a number"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Each malformed row is an error naming the file and its line, before anything runs.
TEST(InitialParticles, ParticleListErrorsNameFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "cgcm_scene_test_errors";
  std::filesystem::create_directories(dir);
  const std::string good = "1e-4,1e-4,1e-4,5e-5\n";
  const std::pair<std::string, std::string> cases[] = {
      {"1e-4,nan,1e-4,5e-5", "'nan' is not a number"},
      {"1e-4,1e-4,inf,5e-5", "'inf' is not a number"},
      {"1e-4,1.5e-4x,1e-4,5e-5", "'1.5e-4x' is not a number"},
      {"1e-4,1e-4,1e-4", "expected 4 or 7 columns"},
      {"1e-4,1e-4,1e-4,5e-5,1", "expected 4 or 7 columns"},
      {"1e-4,1e-4,1e-4,-5e-5", "radius must be > 0"},
      {"1e-4,1e-4,1.3e-3,5e-5", "z = 0.0013 m is outside the box [0, 0.0012)"},
      {"-1e-6,1e-4,1e-4,5e-5", "x = -1e-06 m is outside the box"},
      {"1e-4,1.25e-3,1e-4,5e-5", "y = 0.00125 m is outside the box"},
      // two particles at one centre: no contact normal, the first force was NaN (scene fuzzer)
      {"1e-4,1e-4,1e-4,5e-5", "the same centre as the one on line 2"},
  };
  for (const auto& [row, message] : cases) {
    std::ofstream(dir / "list.csv") << "# x,y,z,r\n" << good << row << "\n";
    const auto s = cs::parse_scene(
        "[domain]\nsize=[12,12,12]\n[material]\nd=1e-4\n[initial]\nkind=\"file\"\nfile=\"list.csv\"\n"
        "[run]\nduration=1e-3\n",
        (dir / "s.toml").string());
    try {
      (void)sim::read_particle_file(s);
      ADD_FAILURE() << "accepted: " << row;
    } catch (const cs::SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("list.csv:3: "), std::string::npos) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
  }
  // spaces around numbers and CRLF line ends are fine
  std::ofstream(dir / "list.csv") << "1e-4, 1e-4 ,1e-4,5e-5\r\n3e-4,3e-4,3e-4,5e-5\r\n";
  EXPECT_EQ(sim::read_particle_file(cs::parse_scene("[domain]\nsize=[12,12,12]\n[material]\nd=1e-4\n[initial]\nkind="
                                                   "\"file\"\nfile=\"list.csv\"\n[run]\nduration=1e-3\n",
                                                   (dir / "s.toml").string()))
                .n_owned,
            2u);
  std::filesystem::remove_all(dir);
}

// Heavy overlaps in a file: reported with the launch speed their Hertz energy implies
// (checked against U = (8/15) Y* sqrt(r*) delta^{5/2} by hand), and relaxed on request.
TEST(InitialParticles, HeavyOverlapsAreReportedAndRelaxedOnRequest) {
  const auto dir = std::filesystem::temp_directory_path() / "cgcm_scene_test_overlap";
  std::filesystem::create_directories(dir);
  // two spheres of d = 100 um, centres 70 um apart: overlap 30 um = 30 % of d
  std::ofstream(dir / "pair.csv") << "6e-4,6e-4,6e-4,5e-5,0.01,0,0\n6.7e-4,6e-4,6e-4,5e-5,-0.01,0,0\n";
  const std::string text =
      "[domain]\nsize=[12,12,12]\n[material]\nd=1e-4\nY_soft=1e7\nnu=0.3\nrho_p=2000\n"
      "[initial]\nkind=\"file\"\nfile=\"pair.csv\"\n[run]\nduration=1e-3\n";
  const auto s = cs::parse_scene(text, (dir / "s.toml").string());
  const auto as_given = sim::build_system(s);
  const auto r = sim::largest_overlap(as_given);
  EXPECT_NEAR(r.fraction, 0.3, 1e-12);
  const double y_eff = 1e7 / (2.0 * (1.0 - 0.09)), r_eff = 2.5e-5, delta = 3e-5;
  const double m = 2000.0 * std::numbers::pi * 1e-12 / 6.0, m_eff = 0.5 * m;
  const double u = 8.0 / 15.0 * y_eff * std::sqrt(r_eff) * std::pow(delta, 2.5);
  EXPECT_NEAR(r.launch_speed, std::sqrt(2.0 * u / m_eff), 1e-9 * r.launch_speed);
  EXPECT_TRUE(r.heavy(s.time_step.max_impact_speed));
  EXPECT_NE(r.describe(s).find("overlap by 30 %"), std::string::npos) << r.describe(s);

  std::string relaxed_text = text;
  relaxed_text.replace(relaxed_text.find("[run]"), 5, "relax=true\n[run]");
  const auto relaxed = sim::build_system(cs::parse_scene(relaxed_text, (dir / "s.toml").string()));
  EXPECT_LT(sim::largest_overlap(relaxed).fraction, sim::kRelaxTolerance);
  const auto& p = relaxed.particles();
  for (std::size_t i = 0; i < p.n_owned; ++i)  // the file's velocities are kept
    EXPECT_EQ(p.v[i].x, p.id[i] == 0 ? 0.01 : -0.01);
  std::filesystem::remove_all(dir);
}

}  // namespace
