// Initial particles: the target phi is met without overlaps, velocities have the asked
// rms and zero total momentum, the dense start relaxes, lists are read with clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "solver/scene/initial_particles.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/scene/scene_system.hpp"

namespace cs = cgcm::scene;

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
  const auto p = cs::make_initial_particles(s);
  EXPECT_NEAR(solid_fraction(p, s), 0.3, 0.3 / static_cast<double>(p.n_owned));
  EXPECT_LE(max_overlap(p, s), 0.0);
}

TEST(InitialParticles, LatticeMeetsPhiWithoutOverlap) {
  const auto s = scene("lattice", 0.5);  // 12^3 sites at exactly 1 d: touching, not overlapping
  const auto p = cs::make_initial_particles(s);
  EXPECT_NEAR(solid_fraction(p, s), 0.5, 0.5 / static_cast<double>(p.n_owned));
  EXPECT_LE(max_overlap(p, s), 1e-12);
  const auto s2 = scene("lattice", 0.4);
  const auto p2 = cs::make_initial_particles(s2);
  EXPECT_LE(max_overlap(p2, s2), 0.0);
}

TEST(InitialParticles, VelocitiesHaveTheRmsAndNoNetMomentum) {
  const auto s = scene("random", 0.2, 0.2);
  const auto p = cs::make_initial_particles(s);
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
  const auto a = cs::make_initial_particles(scene("random", 0.2));
  const auto b = cs::make_initial_particles(scene("random", 0.2));
  ASSERT_EQ(a.n_owned, b.n_owned);
  for (std::size_t i = 0; i < a.n_owned; ++i) EXPECT_EQ(a.x[i][0], b.x[i][0]);
}

TEST(InitialParticles, DenseStartRelaxesToSmallOverlaps) {
  const auto s = scene("random_dense", 0.58, 0.0);
  auto sys = cs::build_system(s);
  EXPECT_LT(sys.max_overlap_fraction(), 0.0051);
  EXPECT_NEAR(solid_fraction(sys.particles(), s), 0.58, 0.01);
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
  const auto p = cs::make_initial_particles(s);
  ASSERT_EQ(p.n_owned, 2u);
  EXPECT_DOUBLE_EQ(p.v[1][0], -0.1);
  std::string t2 = text;
  t2.replace(t2.find("list.csv"), 8, "bad.csv");
  try {
    (void)cs::make_initial_particles(cs::parse_scene(t2, (dir / "s.toml").string()));
    FAIL();
  } catch (const cs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2: 'abc' is not a number"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
