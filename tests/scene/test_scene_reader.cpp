// Scene files: values arrive in SI, and every kind of bad input is one clear error that
// names the file, line, key and allowed values.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"

namespace cs = cgcm::scene;

namespace {

const std::string kMinimal = R"(name = "t"
[domain]
size = [10, 12, 14]
unit = "d"

[material]
d = 1e-4
Y_soft = 1e6

[initial]
kind = "random"
phi = 0.2

[run]
duration = 2
unit = "tau_st"
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)cs::parse_scene(text, "scene.toml", overrides);
  } catch (const cs::SceneError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& text, const std::string& after, const std::string& insert) {
  std::string s = text;
  const auto pos = s.find(after);
  EXPECT_NE(pos, std::string::npos) << after;
  s.insert(pos + after.size(), insert);
  return s;
}

TEST(SceneReader, MinimalSceneInSI) {
  const auto s = cs::parse_scene(kMinimal, "scene.toml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.domain.size[0], 10 * 1e-4);
  EXPECT_DOUBLE_EQ(s.domain.size[2], 14 * 1e-4);
  const double tau = 1500.0 * 1e-8 / (18.0 * 1.8e-5);  // rho_p d^2 / (18 mu_g), defaults
  EXPECT_NEAR(s.run.duration, 2.0 * tau, 1e-15);
  EXPECT_EQ(s.effects.cohesion, cs::Cohesion::none);
  EXPECT_FALSE(s.effects.gravity);
  EXPECT_NEAR(s.gas.cell_size, 3e-4, 1e-18);
}

TEST(SceneReader, UnknownKeyNamesLineAndSuggests) {
  const std::string e = error_of(with(kMinimal, "Y_soft = 1e6\n", "restitution = 0.9\n"));
  EXPECT_NE(e.find("scene.toml:9"), std::string::npos) << e;
  EXPECT_NE(e.find("[material] restitution is not a known key"), std::string::npos) << e;
  const std::string e2 = error_of(with(kMinimal, "Y_soft = 1e6\n", "e_pp = 0.8\n"));
  EXPECT_NE(e2.find("did you mean 'e_p'"), std::string::npos) << e2;
  const std::string e3 = error_of(with(kMinimal, "name = \"t\"\n", "[effect]\nfriction = false\n"));
  EXPECT_NE(e3.find("did you mean 'effects'"), std::string::npos) << e3;
}

TEST(SceneReader, WrongTypeAndRange) {
  EXPECT_NE(error_of(with(kMinimal, "Y_soft = 1e6\n", "e_p = \"high\"\n")).find("e_p must be a number, not a string"),
            std::string::npos);
  const std::string e = error_of(with(kMinimal, "Y_soft = 1e6\n", "e_p = 1.5\n"));
  EXPECT_NE(e.find("scene.toml:9: [material] e_p = 1.5 is outside the allowed range (0, 1]"), std::string::npos) << e;
  EXPECT_NE(error_of(with(kMinimal, "Y_soft = 1e6\n", "rho_p = -3\n")).find("rho_p = -3"), std::string::npos);
  EXPECT_NE(error_of(with(kMinimal, "unit = \"d\"\n", "periodic = [true, false, true]\n")).find("triply periodic"),
            std::string::npos);
}

TEST(SceneReader, SoftModulusAboveRealIsAnError) {
  const std::string e = error_of(with(kMinimal, "Y_soft = 1e6\n", "Y_real = 1e5\n"));
  EXPECT_NE(e.find("Y_soft = 1e+06 Pa exceeds Y_real = 100000 Pa"), std::string::npos) << e;
}

TEST(SceneReader, PhiAboveRandomClosePackingAndImpossibleInsertion) {
  std::string s = kMinimal;
  s.replace(s.find("phi = 0.2"), 9, "phi = 0.7");
  EXPECT_NE(error_of(s).find("phi = 0.7 is outside the allowed range (0, 0.64)"), std::string::npos) << error_of(s);
  s = kMinimal;
  s.replace(s.find("phi = 0.2"), 9, "phi = 0.45");
  const std::string e = error_of(s);
  EXPECT_NE(e.find("impossible insertion"), std::string::npos) << e;
  EXPECT_NE(e.find("random_dense"), std::string::npos) << e;
}

TEST(SceneReader, TimeStepAboveStabilityLimit) {
  const std::string ts = "\n[time_step]\nrule = \"explicit\"\ndt = 1e-3\n";
  const std::string e = error_of(kMinimal + ts);
  EXPECT_NE(e.find("[time_step] dt = 0.001 s is above the stability limit"), std::string::npos) << e;
  EXPECT_NE(e.find("allow_dt_above_limit"), std::string::npos) << e;
  EXPECT_EQ(error_of(kMinimal + ts + "allow_dt_above_limit = true\n"), "");
  EXPECT_EQ(error_of(kMinimal + "\n[time_step]\nrule = \"explicit\"\ndt = 1e-8\n"), "");
}

TEST(SceneReader, OldNameOfAllowDtAboveLimitIsReadAndNoted) {
  const std::string ts = "\n[time_step]\nrule = \"explicit\"\ndt = 1e-3\n";
  const auto old = cs::parse_scene(kMinimal + ts + "i_know = true\n", "scene.toml");
  EXPECT_TRUE(old.time_step.allow_dt_above_limit);
  ASSERT_EQ(old.deprecations.size(), 1u);
  EXPECT_NE(old.deprecations[0].find("[time_step] i_know is the old name of allow_dt_above_limit"), std::string::npos)
      << old.deprecations[0];
  EXPECT_TRUE(cs::parse_scene(kMinimal + ts + "allow_dt_above_limit = true\n", "scene.toml").deprecations.empty());
  const std::string both = error_of(kMinimal + ts + "i_know = true\nallow_dt_above_limit = true\n");
  EXPECT_NE(both.find("give only one of them"), std::string::npos) << both;
}

TEST(SceneReader, ShearRateUnitsAndLimits) {
  const auto s = cs::parse_scene(kMinimal + "\n[shear]\nrate = 500.0\n", "scene.toml");
  EXPECT_EQ(s.shear.rate, 500.0);
  EXPECT_EQ(cs::parse_scene(kMinimal, "scene.toml").shear.rate, 0.0);  // left out: no shear
  EXPECT_FALSE(cs::same_physics(s, cs::parse_scene(kMinimal, "scene.toml")));
  // in units of 1/tau_p^St (tau = rho_p d^2 / (18 mu_g))
  const auto t = cs::parse_scene(kMinimal + "\n[shear]\nrate = 2.0\nunit = \"1/tau_st\"\n", "scene.toml");
  EXPECT_DOUBLE_EQ(t.shear.rate, 2.0 / cs::stokes_time(t));
  // neighbours at gamma_dot d = 2 m/s: beyond the 1 m/s the time step resolves
  const std::string e = error_of(kMinimal + "\n[shear]\nrate = 2e4\n");
  EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[shear] rate = 20000 1/s"), std::string::npos) << e;
  EXPECT_NE(e.find("|rate| <= 10000 1/s"), std::string::npos) << e;
  EXPECT_EQ(error_of(kMinimal + "\n[shear]\nrate = 2e4\n[time_step]\nmax_impact_speed = 3.0\n"), "");
  EXPECT_NE(error_of(kMinimal + "\n[shear]\n").find("rate"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "\n[shear]\nrate = 100.0\nunit = \"Hz\"\n").find("\"1/s\", \"1/tau_st\""),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "\n[shear]\nrate = 100.0\n[effects]\ngravity = true\n").find("no gravity"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "\n[shear]\nrate = 100.0\nspeed = 1.0\n").find("speed"), std::string::npos);
}

// [shear] stress: stress-controlled shear (the rate is the start's), its plate mass (in the
// particles' mass per area) and control interval; another stress is another physics.
TEST(SceneReader, ShearStressControl) {
  const std::string sh = "\n[shear]\nrate = 50.0\n";
  const auto s = cs::parse_scene(kMinimal + sh + "stress = 0.6\n", "scene.toml");
  ASSERT_TRUE(s.shear.controlled());
  EXPECT_EQ(*s.shear.stress, 0.6);
  EXPECT_EQ(s.shear.plate_mass, 1.0);
  EXPECT_EQ(s.shear.control_interval, 10u);
  EXPECT_FALSE(cs::parse_scene(kMinimal + sh, "scene.toml").shear.controlled());
  const auto t = cs::parse_scene(kMinimal + sh + "stress = 0.6\nplate_mass = 0.1\ncontrol_interval = 3\n", "scene.toml");
  EXPECT_EQ(t.shear.plate_mass, 0.1);
  EXPECT_EQ(t.shear.control_interval, 3u);
  EXPECT_FALSE(cs::same_physics(s, t));
  EXPECT_FALSE(cs::same_physics(s, cs::parse_scene(kMinimal + sh + "stress = 0.7\n", "scene.toml")));
  const std::string zero = error_of(kMinimal + "\n[shear]\nrate = 0.0\nstress = 0.6\n");
  EXPECT_NE(zero.find("[shear] rate = 0 with a stress"), std::string::npos) << zero;
  const std::string mass = error_of(kMinimal + sh + "stress = 0.6\nplate_mass = 0.0\n");
  EXPECT_NE(mass.find("plate_mass"), std::string::npos) << mass;
  const std::string interval = error_of(kMinimal + sh + "stress = 0.6\ncontrol_interval = 0\n");
  EXPECT_NE(interval.find("control_interval"), std::string::npos) << interval;
  const std::string alone = error_of(kMinimal + sh + "plate_mass = 0.1\n");
  EXPECT_NE(alone.find("only used with a stress"), std::string::npos) << alone;
  EXPECT_NE(error_of(kMinimal + sh + "stress = \"high\"\n").find("stress"), std::string::npos);
}

// [neighbour] skin, in particle diameters: a cost knob (results change by round-off), so a
// run resumes only with its own skin; the ghost shell of range + skin must fit twice in the
// shortest box length (10 d here: skin <= 5 - 1).
TEST(SceneReader, NeighbourSkinInDiametersWithinTheBox) {
  const auto s = cs::parse_scene(kMinimal + "\n[neighbour]\nskin = 0.1\n", "scene.toml");
  EXPECT_EQ(s.neighbour.skin, 0.1);
  const auto plain = cs::parse_scene(kMinimal, "scene.toml");
  EXPECT_EQ(plain.neighbour.skin, 0.3);  // dem::SystemConfig's skin_fraction
  EXPECT_FALSE(cs::same_physics(s, plain));
  EXPECT_EQ(error_of(kMinimal + "\n[neighbour]\nskin = 4.0\n"), "");
  const std::string e = error_of(kMinimal + "\n[neighbour]\nskin = 4.5\n");
  EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[neighbour] skin"), std::string::npos) << e;
  EXPECT_NE(e.find("4.5"), std::string::npos) << e;
  EXPECT_NE(e.find("4]"), std::string::npos) << e;  // the allowed range (0, 4]
  EXPECT_NE(error_of(kMinimal + "\n[neighbour]\nskin = 0.0\n").find("[neighbour] skin"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "\n[neighbour]\nskin = -0.1\n").find("[neighbour] skin"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "\n[neighbour]\nskn = 0.1\n").find("skin"), std::string::npos);  // did you mean
  // the effective scene keeps it and reads back to the same value
  EXPECT_NE(s.text.find("[neighbour]"), std::string::npos) << s.text;
  EXPECT_EQ(cs::parse_scene(s.text, "effective.toml").neighbour.skin, 0.1);
}

TEST(SceneReader, CohesionNeedsAHamakerConstant) {
  const std::string e = error_of(kMinimal + "\n[effects]\ncohesion = \"plain\"\n");
  EXPECT_NE(e.find("A_real is 0"), std::string::npos) << e;
  EXPECT_NE(error_of(kMinimal + "\n[effects]\ncohesion = \"sticky\"\n").find("\"off\", \"plain\", \"modified\""),
            std::string::npos);
}

TEST(SceneReader, OverridesApplyAndAreRecorded) {
  const auto base = cs::parse_scene(kMinimal, "scene.toml");
  const auto s = cs::parse_scene(kMinimal, "scene.toml", {"material.e_p=0.7", "effects.friction=false"});
  EXPECT_DOUBLE_EQ(s.material.e_p, 0.7);
  EXPECT_FALSE(s.effects.friction);
  EXPECT_NE(s.hash, base.hash);
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"material.e_p=0.7", "effects.friction=false"}));
  EXPECT_EQ(s.original_text, kMinimal);
  EXPECT_NE(s.text.find("e_p = 0.7\n"), std::string::npos) << s.text;  // the effective scene has them applied
  EXPECT_NE(error_of(kMinimal, {"material.e_pp=0.7"}).find("did you mean 'e_p'"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"material.e_p=0.7.1"}).find("not valid TOML"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"noequals"}).find("table.key=value"), std::string::npos);
}

TEST(SceneReader, SyntaxErrorIsReported) { EXPECT_NE(error_of("name = \n").find("not valid TOML"), std::string::npos); }

TEST(SceneReader, MissingFileIsAClearError) {
  try {
    (void)cs::read_scene("/nonexistent/scene.toml");
    FAIL();
  } catch (const cs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml: cannot open"), std::string::npos);
  }
}

// Every scene shipped in reproduce/scenes parses and validates.
TEST(SceneReader, ShippedScenesAreValid) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(CGCM_SOURCE_DIR "/reproduce/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW((void)cs::read_scene(entry.path())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 20u);
}

// The effective scene (Scene::text) is a scene that parses to the same simulation, and
// writing it again gives the same text: its hash is the scene's identity.
void expect_effective_scene_round_trips(const cs::Scene& s) {
  const auto again = cs::parse_scene(s.text, "/elsewhere/scene.toml");
  EXPECT_TRUE(cs::same_physics(s, again)) << s.file;
  EXPECT_EQ(again.run, s.run) << s.file;
  EXPECT_EQ(again.name, s.name) << s.file;
  EXPECT_EQ(again.text, s.text) << s.file;
  EXPECT_EQ(again.hash, s.hash) << s.file;
}

TEST(SceneReader, EffectiveSceneRunsTheSameScene) {
  expect_effective_scene_round_trips(cs::parse_scene(kMinimal, "scene.toml"));
  expect_effective_scene_round_trips(cs::parse_scene(
      kMinimal, "dir/my_scene.toml",
      {"material.e_p=0.7", "run.duration=0.1", "seed=12", "gravity.direction=[1, 0, -1]", "name=\"a \\\"q\\\"\""}));
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(CGCM_SOURCE_DIR "/reproduce/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    expect_effective_scene_round_trips(cs::read_scene(entry.path(), {"run.duration=0.5", "material.e_p=0.8"}));
    ++n;
  }
  EXPECT_GE(n, 20u);
  // the name the reader took from the file name is written out
  const auto unnamed = cs::parse_scene(kMinimal.substr(kMinimal.find('\n') + 1), "dir/from_file.toml");
  EXPECT_EQ(cs::parse_scene(unnamed.text, "other.toml").name, "from_file");
}

TEST(SceneReader, SnapshotIntervalZeroIsAnError) {
  const std::string e = error_of(kMinimal + "snapshot_interval = 0\n");
  EXPECT_NE(e.find("scene.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("snapshot_interval"), std::string::npos) << e;
  EXPECT_EQ(error_of(kMinimal + "snapshot_interval = 0.5\n"), "");
}

TEST(SceneReader, RelaxIsForParticleFiles) {
  const std::string e = error_of(with(kMinimal, "phi = 0.2\n", "relax = true\n"));
  EXPECT_NE(e.find("[initial] relax"), std::string::npos) << e;
  EXPECT_NE(e.find("kind = \"file\""), std::string::npos) << e;
}

// A scene this version's gas coupling cannot run is refused by the reader, so `cgcm info`
// refuses it as `cgcm run` does.
TEST(SceneReader, PressureGradientForceOffIsRefusedWithGas) {
  const std::string e =
      error_of(kMinimal + "\n[effects]\ngas = true\npressure_gradient_force = false\n[gas]\ncell_size = 2\n");
  EXPECT_NE(e.find("pressure_gradient_force = false is not supported"), std::string::npos) << e;
}

}  // namespace

// The gas grid must tile the periodic box; the reader says so (with the line of cell_size),
// so `cgcm info` refuses the scene just as `cgcm run` does.
TEST(SceneReader, GasCellSizeMustDivideTheBox) {
  const std::string gas = "\n[effects]\ngas = true\n[gas]\ncell_size = 3\n";
  const std::string e = error_of(kMinimal + gas);  // 10 x 12 x 14 d: 3 d divides only 12
  EXPECT_NE(e.find("scene.toml:21: [gas] cell_size = 3 d does not divide the box length 10 d along x"), std::string::npos)
      << e;
  EXPECT_EQ(error_of(kMinimal + gas, {"domain.size=[9,12,15]"}), "");
  EXPECT_EQ(error_of(kMinimal + "\n[gas]\ncell_size = 3\n"), "");  // no gas effect: no grid, nothing to tile
}

// Found by the scene fuzzer (tests/scene/fuzz_scene_reader.py): toml11 reads an integer
// beyond 64 bits as INT64_MAX (decimal, hex, octal) or wrapped (binary), and a float beyond
// DBL_MAX as DBL_MAX, without an error; the reader must not use such a silently different value.
TEST(SceneReader, LiteralsBeyondTheirTypeAreErrors) {
  const std::string e = error_of(with(kMinimal, "name = \"t\"\n", "seed = 99999999999999999999\n"));
  EXPECT_NE(e.find("scene.toml:2: [top level] seed = 99999999999999999999 does not fit a 64-bit integer"),
            std::string::npos)
      << e;
  // a binary literal toml11 would read with a signed overflow (UBSan) is refused before it
  const std::string b = error_of(with(kMinimal, "name = \"t\"\n", "seed = 0b" + std::string(70, '1') + "\n"));
  EXPECT_NE(b.find("scene.toml:2: the binary integer 0b1111111111111111111111... has 70 digits; at most 62"),
            std::string::npos)
      << b;
  EXPECT_NE(error_of(kMinimal, {"seed=0b" + std::string(63, '1')}).find("has 63 digits"), std::string::npos);
  EXPECT_EQ(cs::parse_scene(kMinimal, "scene.toml", {"seed=0b" + std::string(62, '1')}).seed, (1ull << 62) - 1);
  const std::string y = error_of(with(kMinimal, "Y_soft = 1e6\n", "Y_real = 18446744073709551616\n"));
  EXPECT_NE(y.find("scene.toml:9: [material] Y_real = 18446744073709551616 does not fit a 64-bit integer"),
            std::string::npos)
      << y;
  const std::string f = error_of(with(kMinimal, "Y_soft = 1e6\n", "Y_real = 1e309\n"));
  EXPECT_NE(f.find("[material] Y_real = 1e309 is beyond the largest double"), std::string::npos) << f;
  const std::string t = error_of(kMinimal, {"domain.size=[10, 12, 1_000_000_000_000_000_000_000]"});
  EXPECT_NE(t.find("[domain] size = 1000000000000000000000 does not fit a 64-bit integer"), std::string::npos) << t;
  // the largest values that are really there still read
  EXPECT_EQ(error_of(with(kMinimal, "name = \"t\"\n", "seed = 0x3fff_ffff_ffff_ffff\n")), "");
  EXPECT_EQ(cs::parse_scene(kMinimal, "scene.toml", {"seed=4611686018427387904"}).seed, 4611686018427387904ull);
}

// Each value in range, but a product of them is not a usable double or a possible grid.
TEST(SceneReader, DerivedQuantitiesMustBeUsable) {
  // size in d times a huge d overflows to inf (it reached `cgcm info` as an infinite box)
  const std::string box = error_of(kMinimal, {"material.d=1e308"});
  EXPECT_NE(box.find("[domain] size: the box length along x overflows in metres"), std::string::npos) << box;
  // duration in tau_st times a huge tau_p^St
  const std::string dur = error_of(kMinimal, {"material.rho_p=1e308", "run.duration=1e10"});
  EXPECT_NE(dur.find("[run] duration is inf s in seconds: not a usable time"), std::string::npos) << dur;
  // a direction whose length overflows normalised gravity to zero without a word
  const std::string dir = error_of(kMinimal + "\n[gravity]\ndirection = [1e300, 1e300, 0]\n");
  EXPECT_NE(dir.find("[gravity] direction: its length overflows"), std::string::npos) << dir;
  // 2e4^3 cells: the cell count overflowed long long in `cgcm info` (signed overflow)
  const std::string grid = kMinimal + "\n[effects]\ngas = true\n[gas]\ncell_size = 1\n";
  const std::string g = error_of(grid, {"domain.size=[20000, 20000, 20000]"});
  EXPECT_NE(g.find("[gas] cell_size: the gas grid would have 8e+12 cells"), std::string::npos) << g;
  EXPECT_EQ(error_of(grid, {"domain.size=[1000, 1000, 1000]"}), "");  // 1e9 cells: can be indexed
}

// Failures that surfaced in `cgcm info` as messages from the physics without the file name.
TEST(SceneReader, PhysicsWithoutSolutionIsASceneError) {
  const std::string light = error_of(with(kMinimal, "Y_soft = 1e6\n", "rho_p = 1\n"));
  EXPECT_NE(light.find("scene.toml:9: [material] rho_p = 1 kg/m^3 is not above the gas density rho_g = 1.3"),
            std::string::npos)
      << light;
  const std::string coh = "\n[effects]\ncohesion = \"modified\"\n";
  const std::string e = error_of(with(kMinimal, "Y_soft = 1e6\n", "A_real = 1e-18\ns_min_real = 1e-4\n") + coh);
  EXPECT_NE(e.find("[effects] cohesion = \"modified\" has no soft-contact parameters for this [material] "
                   "(solve_modified_cohesion: s_min^R >= s_max"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(with(kMinimal, "Y_soft = 1e6\n", "A_real = 1e-18\n") + coh), "");
}
