// `cgcm run` end to end on a small scene: outputs, summary budgets, refusal to overwrite.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "solver/app/run_driver.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/scene/scene_reader.hpp"

namespace fs = std::filesystem;

namespace {

const char* kScene = R"(name = "tiny"
seed = 3
[domain]
size = [8, 8, 8]
[material]
d = 1e-4
Y_soft = 1e6
[effects]
friction = true
rotation = true
[initial]
kind = "random"
phi = 0.2
speed_rms = 0.3
[run]
unit = "s"
duration = 2e-4
snapshot_interval = 1e-4
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cgcm_test_run_" + name);
  fs::remove_all(d);
  return d;
}

// Positions and velocities of two checkpoints equal bit for bit.
void expect_same_particles(const cgcm::io::Checkpoint& ca, const cgcm::io::Checkpoint& cb) {
  ASSERT_EQ(ca.particles.n_owned, cb.particles.n_owned);
  EXPECT_EQ(
      0, std::memcmp(ca.particles.x.data(), cb.particles.x.data(), ca.particles.x.size() * sizeof(ca.particles.x[0])));
  EXPECT_EQ(
      0, std::memcmp(ca.particles.v.data(), cb.particles.v.data(), ca.particles.v.size() * sizeof(ca.particles.v[0])));
}

TEST(Run, WritesSnapshotsCheckpointAndSummary) {
  const auto dir = fresh_dir("outputs");
  const auto s = cgcm::scene::parse_scene(kScene, "tiny.toml");
  const auto summary = cgcm::app::run_scene(s, {dir, false, false});
  EXPECT_EQ(summary["status"], "finished");
  EXPECT_EQ(summary["snapshots"].get<int>(), 2);
  EXPECT_TRUE(fs::exists(dir / "particles.pvd"));
  EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "scene.toml"));
  // momentum of a periodic, gravity-free box is conserved to round-off
  const auto& p0 = summary["budget_initial"]["momentum_kg_m_s"];
  const auto& p1 = summary["budget_final"]["momentum_kg_m_s"];
  const double m = summary["budget_initial"]["mass_kg"].get<double>();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k].get<double>(), p0[k].get<double>(), 1e-12 * m * 0.3);
  // inelastic, frictional collisions only remove energy
  const double e0 = summary["budget_initial"]["kinetic_translational_J"].get<double>() +
                    summary["budget_initial"]["kinetic_rotational_J"].get<double>();
  const double e1 = summary["budget_final"]["kinetic_translational_J"].get<double>() +
                    summary["budget_final"]["kinetic_rotational_J"].get<double>();
  EXPECT_LT(e1, e0);
  EXPECT_GT(e1, 0.0);
  // the last HDF5 snapshot holds every particle at the final time
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(dir / "hdf5")) snaps.push_back(e.path());
  ASSERT_EQ(snaps.size(), 2u);
  std::sort(snaps.begin(), snaps.end());
  const auto snap = cgcm::io::read_snapshot(snaps.back());
  EXPECT_EQ(snap.n_particles(), summary["particles"].get<std::size_t>());
  EXPECT_NEAR(snap.time, summary["time_s"].get<double>(), 1e-15);
  EXPECT_EQ(snap.run.scene_hash, summary["scene"]["hash"].get<std::string>());
  fs::remove_all(dir);
}

TEST(Run, RefusesToOverwriteAnotherRunAndWritesNothing) {
  const auto dir = fresh_dir("refuse");
  const auto s = cgcm::scene::parse_scene(kScene, "tiny.toml");
  (void)cgcm::app::run_scene(s, {dir, false, false, 5});
  const auto before = fs::last_write_time(dir / "summary.json");
  EXPECT_THROW((void)cgcm::app::run_scene(s, {dir, false, false, 5}), std::runtime_error);
  EXPECT_EQ(fs::last_write_time(dir / "summary.json"), before);
  const auto again = cgcm::app::run_scene(s, {dir, true, false, 5});  // --force
  EXPECT_EQ(again["status"], "stopped");
  fs::remove_all(dir);
}

// A fluidized suspension: gas coupled, gravity on, the mean pressure gradient carrying the
// mixture weight (§2.2). The snapshot holds the gas fields; mapped phi integrates to the
// particle volume and the mixture (gas + particles) momentum stays at zero.
TEST(Run, GasCoupledSceneWritesGasFields) {
  const auto dir = fresh_dir("gas");
  std::string text = kScene;
  text.replace(text.find("size = [8, 8, 8]"), 16, "size = [12, 12, 24]");
  text.replace(text.find("[effects]"), 9, "[effects]\ngas = true\ngravity = true");
  text.replace(text.find("speed_rms = 0.3"), 15, "speed_rms = 0.0");
  text.replace(text.find("duration = 2e-4"), 15, "duration = 1e-2");
  text += "[gas]\ncell_size = 3\ncoupling_interval = 10\n[gravity]\ng = 9.81\n";
  const auto s = cgcm::scene::parse_scene(text, "gas.toml");
  const auto summary = cgcm::app::run_scene(s, {dir, false, false, 200});
  ASSERT_EQ(summary["status"], "stopped") << summary.dump(2);
  EXPECT_EQ(summary["gas"]["cells"][2].get<int>(), 8);
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(dir / "hdf5")) snaps.push_back(e.path());
  ASSERT_EQ(snaps.size(), 4u);  // every 1e-4 s = 5 coupling intervals of 10 steps of 2e-6 s
  std::sort(snaps.begin(), snaps.end());
  const auto snap = cgcm::io::read_snapshot(snaps.back());
  ASSERT_TRUE(snap.gas.has_value());
  double phi_sum = 0.0;
  for (const auto& f : snap.gas->fields)
    if (f.name == "phi")
      for (double v : f.values) phi_sum += v;
  const double vc = std::pow(3e-4, 3);
  double vp = 0.0;
  for (double r : snap.radius) vp += 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(phi_sum * vc, vp, 1e-12 * vp);
  // particles fall under gravity; the gas is pushed up: the mixture momentum stays ~0
  const auto& pm = summary["budget_final"]["momentum_kg_m_s"];
  const auto& mm = summary["gas"]["mixture_momentum_final_kg_m_s"];
  const double scale = std::abs(pm[2].get<double>());
  EXPECT_LT(pm[2].get<double>(), 0.0);
  EXPECT_LT(std::abs(mm[2].get<double>()), 1e-9 * scale);
  fs::remove_all(dir);
}

// N steps, stop (checkpoint), --resume to the end == one straight run, bit for bit.
TEST(Run, ResumeIsBitExact) {
  const auto straight_dir = fresh_dir("straight"), split_dir = fresh_dir("split");
  const auto s = cgcm::scene::parse_scene(kScene, "tiny.toml");
  const auto a = cgcm::app::run_scene(s, {straight_dir, false, false});
  const auto first = cgcm::app::run_scene(s, {split_dir, false, false, 77});
  ASSERT_EQ(first["status"], "stopped");
  const auto second = cgcm::app::run_scene(s, {split_dir, false, false, UINT64_MAX, true});
  ASSERT_EQ(second["status"], "finished");
  EXPECT_EQ(second["resumed_at"]["step"].get<std::uint64_t>(), 77u);
  EXPECT_EQ(second["steps"], a["steps"]);
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(straight_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(split_dir));
  expect_same_particles(ca, cb);
  EXPECT_EQ(ca.history_values.size(), cb.history_values.size());
  EXPECT_EQ(0, std::memcmp(ca.history_values.data(), cb.history_values.data(),
                           ca.history_values.size() * sizeof(ca.history_values[0])));
  EXPECT_EQ(ca.time, cb.time);
  // the same snapshots, same steps
  std::vector<std::string> na, nb;
  for (const auto& e : fs::directory_iterator(straight_dir / "hdf5")) na.push_back(e.path().filename());
  for (const auto& e : fs::directory_iterator(split_dir / "hdf5")) nb.push_back(e.path().filename());
  std::sort(na.begin(), na.end());
  std::sort(nb.begin(), nb.end());
  EXPECT_EQ(na, nb);
  // another physics is refused; a longer duration is fine
  const auto other = cgcm::scene::parse_scene(kScene, "tiny.toml", {"material.e_p=0.5"});
  EXPECT_THROW((void)cgcm::app::run_scene(other, {split_dir, false, false, UINT64_MAX, true}), std::runtime_error);
  const auto longer = cgcm::scene::parse_scene(kScene, "tiny.toml", {"run.duration=3e-4"});
  const auto third = cgcm::app::run_scene(longer, {split_dir, false, false, UINT64_MAX, true});
  EXPECT_EQ(third["status"], "finished");
  EXPECT_NEAR(third["time_s"].get<double>(), 3e-4, s.run.duration * 1e-2);
  fs::remove_all(straight_dir);
  fs::remove_all(split_dir);
}

// A sheared scene ([shear] rate, Lees-Edwards boundary): --resume continues bit for bit
// (the checkpoint carries the image offset), and the summary records the rate, the offset
// and at every snapshot the whole-box T, pressure and shear stress (> 0: it resists the shear).
TEST(Run, ShearedResumeIsBitExact) {
  const auto straight_dir = fresh_dir("sheared_straight"), split_dir = fresh_dir("sheared_split");
  const auto s = cgcm::scene::parse_scene(kScene, "tiny.toml", {"shear.rate=3000.0"});
  ASSERT_EQ(s.shear.rate, 3000.0);
  const auto a = cgcm::app::run_scene(s, {straight_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto first = cgcm::app::run_scene(s, {split_dir, false, false, 77});
  ASSERT_EQ(first["status"], "stopped");
  const auto second = cgcm::app::run_scene(s, {split_dir, false, false, UINT64_MAX, true});
  ASSERT_EQ(second["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(straight_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(split_dir));
  expect_same_particles(ca, cb);
  EXPECT_GT(ca.particles.shear.offset, 0.0);
  EXPECT_EQ(ca.particles.shear.offset, cb.particles.shear.offset);
  EXPECT_EQ(a["shear"]["rate_1_s"].get<double>(), 3000.0);
  EXPECT_EQ(a["shear"]["offset_final_m"].get<double>(), ca.particles.shear.offset);
  const auto& series = a["shear"]["series"];
  ASSERT_EQ(series.size(), 2u);
  for (const auto& e : series) {
    EXPECT_GT(e["temperature"].get<double>(), 0.0);
    EXPECT_GT(e["pressure_Pa"].get<double>(), 0.0);
    EXPECT_EQ(e["layer_mean_cx_m_s"].size(), 4u);  // 8 d high box: layers of 2 d
    EXPECT_LE(e["temperature_local"].get<double>(), e["temperature"].get<double>());
  }
  EXPECT_GT(series[1]["shear_stress_Pa"].get<double>(), 0.0);
  // the snapshot holds the same record, and the run's other physics is refused on resume
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(straight_dir / "hdf5")) snaps.push_back(e.path());
  std::sort(snaps.begin(), snaps.end());
  const auto snap = cgcm::io::read_snapshot(snaps.back());
  ASSERT_TRUE(snap.shear.has_value());
  EXPECT_EQ(snap.shear->shear_stress, series[1]["shear_stress_Pa"].get<double>());
  EXPECT_EQ(snap.shear->rate, 3000.0);
  EXPECT_EQ(snap.shear->layer_mean_cx.size(), 4u);
  for (const auto& x : snap.position) EXPECT_TRUE(x.z >= 0.0 && x.z < snap.box_length.z);
  const auto faster = cgcm::scene::parse_scene(kScene, "tiny.toml", {"shear.rate=4000.0"});
  EXPECT_THROW((void)cgcm::app::run_scene(faster, {split_dir, false, false, UINT64_MAX, true}), std::runtime_error);
  fs::remove_all(straight_dir);
  fs::remove_all(split_dir);
}

// A stress-controlled sheared scene ([shear] stress): the images are driven by the applied
// stress against the box's own (dem::ShearStressControl), so the rate leaves its start value:
// with no stress applied the material's resistance brakes the box, with 3x its stress the box
// speeds up. --resume from a step between two control updates continues bit for bit (the
// checkpoint's image speed is the rate), and each snapshot records the rate at its step.
TEST(Run, StressControlledShearFollowsTheStressAndResumesBitExact) {
  const auto braked_dir = fresh_dir("controlled_braked"), split_dir = fresh_dir("controlled_split"),
             driven_dir = fresh_dir("controlled_driven");
  const std::vector<std::string> controlled = {"shear.rate=3000.0", "shear.plate_mass=0.02", "shear.control_interval=4"};
  auto with = [&](const std::string& stress) {
    std::vector<std::string> o = controlled;
    o.push_back("shear.stress=" + stress);
    return cgcm::scene::parse_scene(kScene, "tiny.toml", o);
  };
  const auto braked = with("0.0");
  ASSERT_TRUE(braked.shear.controlled());
  const auto a = cgcm::app::run_scene(braked, {braked_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto& series = a["shear"]["series"];
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(a["shear"]["stress_applied_Pa"].get<double>(), 0.0);
  const double tau = series[0]["shear_stress_Pa"].get<double>();
  EXPECT_GT(tau, 0.0);  // the material resists ...
  EXPECT_LT(series[0]["rate_1_s"].get<double>(), 3000.0);  // ... and brakes the box
  EXPECT_LT(series[1]["rate_1_s"].get<double>(), series[0]["rate_1_s"].get<double>());
  // the same from a stop between two control updates (77 = 4 x 19 + 1)
  const auto first = cgcm::app::run_scene(braked, {split_dir, false, false, 77});
  ASSERT_EQ(first["status"], "stopped");
  const auto second = cgcm::app::run_scene(braked, {split_dir, false, false, UINT64_MAX, true});
  ASSERT_EQ(second["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(braked_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(split_dir));
  expect_same_particles(ca, cb);
  EXPECT_EQ(ca.particles.shear.offset, cb.particles.shear.offset);
  EXPECT_EQ(ca.particles.shear.velocity, cb.particles.shear.velocity);
  EXPECT_EQ(second["shear"]["series"].back()["rate_1_s"].get<double>(), series.back()["rate_1_s"].get<double>());
  // the image speed is gamma_dot L_z with the recorded rate
  EXPECT_DOUBLE_EQ(ca.particles.shear.velocity, series.back()["rate_1_s"].get<double>() * ca.box_length.z);
  // another applied stress is another run: refused on resume
  const auto other = with("1.0");
  EXPECT_THROW((void)cgcm::app::run_scene(other, {split_dir, false, false, UINT64_MAX, true}), std::runtime_error);
  // 3x the material's stress speeds the box up
  const auto d = cgcm::app::run_scene(with(std::to_string(3.0 * tau)), {driven_dir, false, false});
  ASSERT_EQ(d["status"], "finished");
  EXPECT_GT(d["shear"]["series"][0]["rate_1_s"].get<double>(), 3000.0);
  for (const auto& dir : {braked_dir, split_dir, driven_dir}) fs::remove_all(dir);
}

// A stress that drives the rate beyond what the time step resolves ends the run with an
// error naming the key, the rate and the limit; the last checkpoint stays the resume point.
TEST(Run, StressControlledShearBeyondTheResolvedRateFails) {
  const auto dir = fresh_dir("controlled_runaway");
  const auto s = cgcm::scene::parse_scene(
      kScene, "tiny.toml", {"shear.rate=3000.0", "shear.stress=1e6", "shear.plate_mass=0.01", "shear.control_interval=2"});
  const auto a = cgcm::app::run_scene(s, {dir, false, false});
  EXPECT_EQ(a["status"], "failed");
  const std::string error = a["error"].get<std::string>();
  EXPECT_NE(error.find("[shear] stress = 1e+06 Pa drove the shear rate to"), std::string::npos) << error;
  EXPECT_NE(error.find("max_impact_speed"), std::string::npos) << error;
  fs::remove_all(dir);
}

// DIR/scene.toml is the scene that ran: overrides applied, a valid scene that runs the same
// simulation bit for bit (and has the same hash); the file as given sits beside it.
TEST(Run, EffectiveSceneFileRepeatsTheRun) {
  const auto a_dir = fresh_dir("effective_a"), b_dir = fresh_dir("effective_b");
  const std::vector<std::string> overrides = {"material.e_p=0.7", "run.duration=1.5e-4", "domain.size=[7, 8, 9]"};
  const auto s = cgcm::scene::parse_scene(kScene, "tiny.toml", overrides);
  const auto a = cgcm::app::run_scene(s, {a_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  EXPECT_EQ(a["scene"]["overrides"].get<std::vector<std::string>>(), overrides);
  std::ifstream original(a_dir / "scene.original.toml");
  std::ostringstream original_text;
  original_text << original.rdbuf();
  EXPECT_EQ(original_text.str(), kScene);
  const auto again = cgcm::scene::read_scene(a_dir / "scene.toml");
  EXPECT_EQ(again.hash, s.hash);
  EXPECT_DOUBLE_EQ(again.material.e_p, 0.7);
  const auto b = cgcm::app::run_scene(again, {b_dir, false, false});
  EXPECT_EQ(b["steps"], a["steps"]);
  EXPECT_EQ(b["scene"]["hash"], a["scene"]["hash"]);
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(a_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(b_dir));
  expect_same_particles(ca, cb);
  EXPECT_EQ(ca.run.scene_text, cb.run.scene_text);
  fs::remove_all(a_dir);
  fs::remove_all(b_dir);
}

// A history map keyed by the id pair (id_a < id_b), for comparing checkpoints whose lists differ.
std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<double, 3>> histories(const cgcm::io::Checkpoint& c) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<double, 3>> h;
  for (std::size_t k = 0; k < c.history_id_a.size(); ++k) {
    const auto& d = c.history_displacement[k];
    h[{c.history_id_a[k], c.history_id_b[k]}] = {d.x, d.y, d.z};
  }
  return h;
}

// Positions and velocities by particle id (a rebuild may store the particles in another order).
std::map<std::uint32_t, std::array<double, 6>> states_by_id(const cgcm::io::Checkpoint& c) {
  std::map<std::uint32_t, std::array<double, 6>> m;
  const auto& p = c.particles;
  for (std::size_t i = 0; i < p.n_owned; ++i) m[p.id[i]] = {p.x[i].x, p.x[i].y, p.x[i].z, p.v[i].x, p.v[i].y, p.v[i].z};
  return m;
}

// --start-from: a new run with other physics begins from another run's particles,
// velocities and tangential histories, bit for bit, at t = 0, and records where it started
// and what changed; another box is refused before anything is written.
TEST(Run, StartFromAnotherRunsStateWithOtherPhysics) {
  const auto a_dir = fresh_dir("start_a"), b_dir = fresh_dir("start_b"), c_dir = fresh_dir("start_c");
  const auto a = cgcm::app::run_scene(cgcm::scene::parse_scene(kScene, "tiny.toml"), {a_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(a_dir));

  // gravity switched on (it does not enter the pair forces): the start state is A's end state
  cgcm::app::RunOptions at_start{b_dir, false, false, 0};
  at_start.start_from = a_dir;
  const auto b = cgcm::app::run_scene(cgcm::scene::parse_scene(kScene, "tiny.toml", {"effects.gravity=true"}), at_start);
  ASSERT_EQ(b["status"], "stopped");
  EXPECT_EQ(b["started_from"]["changes"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"effects.gravity: (default) -> true"}));
  EXPECT_EQ(b["started_from"]["step"].get<std::uint64_t>(), ca.step);
  EXPECT_EQ(b["time_s"].get<double>(), 0.0);
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(b_dir));
  EXPECT_EQ(states_by_id(ca), states_by_id(cb));
  ASSERT_FALSE(histories(ca).empty());
  EXPECT_EQ(histories(ca), histories(cb));
  EXPECT_EQ(nlohmann::json::parse(cb.run.started_from)["run_id"], ca.run.run_id);  // in the files too

  // cohesion switched on after the warm-up, run to its end
  fs::remove_all(b_dir);
  cgcm::app::RunOptions cohesive{b_dir, false, false};
  cohesive.start_from = a_dir / "checkpoint.h5";
  const auto bc = cgcm::app::run_scene(
      cgcm::scene::parse_scene(kScene, "tiny.toml", {"effects.cohesion=\"modified\"", "material.A_real=1e-19"}),
      cohesive);
  EXPECT_EQ(bc["status"], "finished");
  EXPECT_EQ(bc["started_from"]["changes"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"effects.cohesion: (default) -> \"modified\"", "material.A_real: (default) -> 1e-19"}));
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(b_dir / "hdf5")) snaps.push_back(e.path());
  ASSERT_FALSE(snaps.empty());
  for (const auto& f : snaps)  // every snapshot says where the run began and what changed
    EXPECT_EQ(nlohmann::json::parse(cgcm::io::read_snapshot(f).run.started_from)["changes"], bc["started_from"]["changes"]);
  for (const char* e : {"kinetic_translational_J", "kinetic_rotational_J"}) {  // summed in another order
    const double ea = a["budget_final"][e].get<double>();
    EXPECT_NEAR(bc["budget_initial"][e].get<double>(), ea, 1e-12 * ea) << e;
  }

  const auto other_box = cgcm::scene::parse_scene(kScene, "tiny.toml", {"domain.size=[9, 8, 8]"});
  cgcm::app::RunOptions refused{c_dir, false, false};
  refused.start_from = a_dir;
  EXPECT_THROW((void)cgcm::app::run_scene(other_box, refused), std::runtime_error);
  EXPECT_FALSE(fs::exists(c_dir));
  for (const auto& d : {a_dir, b_dir}) fs::remove_all(d);
}

// --start-from one of a run's snapshots (a time inside its history, e.g. a fluidized window
// before the run slugs): the new run starts from the particles of that snapshot, bit for bit,
// with its tangential springs at zero and the gas fresh, and records which snapshot.
TEST(Run, StartFromASnapshotTakesItsParticles) {
  const auto a_dir = fresh_dir("snapstart_a"), b_dir = fresh_dir("snapstart_b");
  const auto a = cgcm::app::run_scene(cgcm::scene::parse_scene(kScene, "tiny.toml"), {a_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(a_dir / "hdf5")) snaps.push_back(e.path());
  std::sort(snaps.begin(), snaps.end());
  ASSERT_GE(snaps.size(), 2u);
  const fs::path mid = snaps[snaps.size() / 2];
  const auto snap = cgcm::io::read_snapshot(mid);
  cgcm::app::RunOptions at_start{b_dir, false, false, 0};
  at_start.start_from = mid;
  const auto b = cgcm::app::run_scene(
      cgcm::scene::parse_scene(kScene, "tiny.toml", {"effects.cohesion=\"modified\"", "material.A_real=1e-19"}), at_start);
  ASSERT_EQ(b["status"], "stopped");
  EXPECT_EQ(b["started_from"]["snapshot"], mid.string());
  EXPECT_EQ(b["started_from"]["step"].get<std::uint64_t>(), snap.step);
  EXPECT_EQ(b["started_from"]["time_s"].get<double>(), snap.time);
  EXPECT_EQ(b["started_from"]["contact_history"], "reset");
  EXPECT_EQ(b["time_s"].get<double>(), 0.0);
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(b_dir));
  std::map<std::uint32_t, std::array<double, 6>> from_snapshot;
  for (std::size_t i = 0; i < snap.n_particles(); ++i)
    from_snapshot[snap.id[i]] = {snap.position[i].x, snap.position[i].y, snap.position[i].z,
                                 snap.velocity[i].x, snap.velocity[i].y, snap.velocity[i].z};
  EXPECT_EQ(states_by_id(cb), from_snapshot);
  // the springs start from zero: at most the one increment (relative tangential speed x dt)
  // of the first force evaluation, which every new run's start has
  double v_max = 0.0;
  for (const auto& v : snap.velocity) v_max = std::max(v_max, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
  const double one_step = (2.0 * v_max + 1e-12) * b["dt"].get<double>();
  for (const auto& [pair, d] : histories(cb))
    EXPECT_LE(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), one_step) << pair.first << "-" << pair.second;
  for (const auto& d : {a_dir, b_dir}) fs::remove_all(d);
}

// --start-from a run at rest in its frame into a sheared scene: the streaming profile of the
// new rate is added, so every peculiar velocity v - gamma_dot (z - L_z/2) e_x of the new
// start is the old velocity (a particle outside the box is wrapped through the sliding
// face with x and u_x: c is unchanged by that), and the spins gain the mean spin gamma_dot/2 e_y.
TEST(Run, StartFromIntoAShearedSceneAddsTheStreamingProfile) {
  const auto a_dir = fresh_dir("shear_from_a"), b_dir = fresh_dir("shear_from_b");
  const auto a = cgcm::app::run_scene(cgcm::scene::parse_scene(kScene, "tiny.toml"), {a_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(a_dir));
  cgcm::app::RunOptions at_start{b_dir, false, false, 0};
  at_start.start_from = a_dir;
  const double rate = 3000.0;
  const auto b = cgcm::app::run_scene(cgcm::scene::parse_scene(kScene, "tiny.toml", {"shear.rate=3000.0"}), at_start);
  ASSERT_EQ(b["status"], "stopped");
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(b_dir));
  const double lz = cb.box_length.z;
  std::map<std::uint32_t, std::size_t> old_index;
  for (std::size_t i = 0; i < ca.particles.n_owned; ++i) old_index[ca.particles.id[i]] = i;
  ASSERT_EQ(cb.particles.n_owned, ca.particles.n_owned);
  for (std::size_t i = 0; i < cb.particles.n_owned; ++i) {
    const std::size_t k = old_index.at(cb.particles.id[i]);
    const auto& v = cb.particles.v[i];
    const double c_x = v.x - rate * (cb.particles.x[i].z - 0.5 * lz);
    EXPECT_NEAR(c_x, ca.particles.v[k].x, 1e-12) << "id " << cb.particles.id[i];
    EXPECT_EQ(v.y, ca.particles.v[k].y);
    EXPECT_EQ(v.z, ca.particles.v[k].z);
    EXPECT_NEAR(cb.particles.omega[i].y - ca.particles.omega[k].y, 0.5 * rate, 1e-9);
  }
  EXPECT_EQ(b["shear"]["rate_1_s"].get<double>(), rate);
  fs::remove_all(a_dir);
  fs::remove_all(b_dir);
}

// --start-from a stress-controlled run into a stress-controlled scene (a box loaded from the
// state another stress left it in): the other run's rate is its images' speed at the
// checkpoint, not its scene's start rate, so the peculiar velocities carry over under the new
// scene's start rate; the images then slide at that rate.
TEST(Run, StartFromAStressControlledRunTakesItsRateFromTheImages) {
  const auto a_dir = fresh_dir("ctl_from_a"), b_dir = fresh_dir("ctl_from_b");
  const auto a = cgcm::app::run_scene(
      cgcm::scene::parse_scene(kScene, "tiny.toml",
                               {"shear.rate=3000.0", "shear.stress=0.0", "shear.plate_mass=0.02", "shear.control_interval=4"}),
      {a_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(a_dir));
  const double lz = ca.box_length.z;
  const double rate_a = ca.particles.shear.velocity / lz;
  ASSERT_LT(rate_a, 2900.0);  // braked: far from its scene's 3000
  cgcm::app::RunOptions at_start{b_dir, false, false, 0};
  at_start.start_from = a_dir;
  const double rate_b = 1000.0;
  const auto b = cgcm::app::run_scene(
      cgcm::scene::parse_scene(kScene, "tiny.toml", {"shear.rate=1000.0", "shear.stress=0.5"}), at_start);
  ASSERT_EQ(b["status"], "stopped");
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(b_dir));
  EXPECT_DOUBLE_EQ(cb.particles.shear.velocity, rate_b * lz);
  EXPECT_EQ(cb.particles.shear.offset, ca.particles.shear.offset);
  std::map<std::uint32_t, std::size_t> old_index;
  for (std::size_t i = 0; i < ca.particles.n_owned; ++i) old_index[ca.particles.id[i]] = i;
  for (std::size_t i = 0; i < cb.particles.n_owned; ++i) {  // c = v - gamma_dot (z - L_z/2) carried over
    const std::size_t k = old_index.at(cb.particles.id[i]);
    const double c_b = cb.particles.v[i].x - rate_b * (cb.particles.x[i].z - 0.5 * lz);
    const double c_a = ca.particles.v[k].x - rate_a * (ca.particles.x[k].z - 0.5 * lz);
    EXPECT_NEAR(c_b, c_a, 1e-9) << "id " << cb.particles.id[i];
  }
  fs::remove_all(a_dir);
  fs::remove_all(b_dir);
}

// A run killed outright (SIGKILL: no checkpoint at the end, no summary) resumes from the
// checkpoint written with its last snapshot, and ends bit for bit where a straight run ends.
TEST(Run, KilledRunResumesFromItsLastSnapshot) {
  const auto straight_dir = fresh_dir("kill_straight"), killed_dir = fresh_dir("killed");
  std::string text = kScene;
  text.replace(text.find("duration = 2e-4"), 15, "duration = 4e-2");
  text.replace(text.find("snapshot_interval = 1e-4"), 24, "snapshot_interval = 2e-3");
  const fs::path scene_file = fs::temp_directory_path() / "cgcm_test_run_kill.toml";
  {
    std::ofstream os(scene_file);
    os << text;
  }
  const auto s = cgcm::scene::parse_scene(text, scene_file.string());
  const auto a = cgcm::app::run_scene(s, {straight_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  // start the real binary, kill -9 it as soon as its first checkpoint exists
  const fs::path script = fs::temp_directory_path() / "cgcm_test_run_kill.sh";
  {
    std::ofstream os(script);
    os << "'" CGCM_EXE "' run '" << scene_file.string() << "' --out '" << killed_dir.string() << "' --quiet &\n"
       << "pid=$!\nfor i in $(seq 1 4000); do [ -f '" << killed_dir.string() << "/checkpoint.h5' ] && break; sleep 0.005; done\n"
       << "kill -9 $pid\nwait $pid\nexit 0\n";
  }
  const std::string cmd = "bash '" + script.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_TRUE(fs::exists(killed_dir / "checkpoint.h5"));
  ASSERT_FALSE(fs::exists(killed_dir / "summary.json")) << "the run ended before it was killed: the test tests nothing";
  const auto ck0 = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(killed_dir));
  EXPECT_LT(ck0.time, s.run.duration);
  const auto b = cgcm::app::run_scene(s, {killed_dir, false, false, UINT64_MAX, true});
  ASSERT_EQ(b["status"], "finished");
  EXPECT_GT(b["resumed_at"]["step"].get<std::uint64_t>(), 0u);
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(straight_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(killed_dir));
  expect_same_particles(ca, cb);
  EXPECT_EQ(ca.time, cb.time);
  fs::remove_all(straight_dir);
  fs::remove_all(killed_dir);
  fs::remove(scene_file);
  fs::remove(script);
}

// The same for a gas-coupled run: DEM state and gas state (velocity, pressure, void
// fractions, Adams-Bashforth history) restored bit for bit.
TEST(Run, GasCoupledResumeIsBitExact) {
  const auto straight_dir = fresh_dir("gas_straight"), split_dir = fresh_dir("gas_split");
  std::string text = kScene;
  text.replace(text.find("size = [8, 8, 8]"), 16, "size = [12, 12, 24]");
  text.replace(text.find("[effects]"), 9, "[effects]\ngas = true\ngravity = true");
  text += "[gas]\ncell_size = 3\ncoupling_interval = 10\n[gravity]\ng = 9.81\n";
  const auto s = cgcm::scene::parse_scene(text, "gas.toml");
  const auto a = cgcm::app::run_scene(s, {straight_dir, false, false});
  ASSERT_EQ(a["status"], "finished");
  const auto first = cgcm::app::run_scene(s, {split_dir, false, false, 70});  // 7 coupling intervals
  ASSERT_EQ(first["status"], "stopped");
  const auto second = cgcm::app::run_scene(s, {split_dir, false, false, UINT64_MAX, true});
  ASSERT_EQ(second["status"], "finished");
  const auto ca = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(straight_dir));
  const auto cb = cgcm::io::read_checkpoint(cgcm::io::checkpoint_path(split_dir));
  ASSERT_TRUE(ca.gas && cb.gas);
  EXPECT_EQ(
      0, std::memcmp(ca.particles.x.data(), cb.particles.x.data(), ca.particles.x.size() * sizeof(ca.particles.x[0])));
  EXPECT_EQ(
      0, std::memcmp(ca.particles.v.data(), cb.particles.v.data(), ca.particles.v.size() * sizeof(ca.particles.v[0])));
  EXPECT_EQ(ca.gas->u, cb.gas->u);
  EXPECT_EQ(ca.gas->p, cb.gas->p);
  EXPECT_EQ(ca.gas->steps, cb.gas->steps);
  fs::remove_all(straight_dir);
  fs::remove_all(split_dir);
}

// --force over an earlier, longer run: none of its snapshots survive among the new ones.
TEST(Run, ForceLeavesNoSnapshotOfTheEarlierRun) {
  const auto dir = fresh_dir("force_replace");
  const auto longer = cgcm::scene::parse_scene(kScene, "tiny.toml", {"run.duration=4e-4"});
  ASSERT_EQ(cgcm::app::run_scene(longer, {dir, false, false})["snapshots"].get<int>(), 4);
  const auto shorter = cgcm::scene::parse_scene(kScene, "tiny.toml");
  const auto s = cgcm::app::run_scene(shorter, {dir, true, false});
  ASSERT_EQ(s["snapshots"].get<int>(), 2);
  std::size_t h5 = 0, vtp = 0;
  for (const auto& e : fs::directory_iterator(dir / "hdf5")) h5 += e.path().extension() == ".h5";
  for (const auto& e : fs::directory_iterator(dir / "vtk")) vtp += e.path().extension() == ".vtp";
  EXPECT_EQ(h5, 2u);
  EXPECT_EQ(vtp, 2u);
  fs::remove_all(dir);
}

TEST(Run, ImpossibleSceneFailsBeforeWriting) {
  const auto dir = fresh_dir("impossible");
  std::string text = kScene;
  // a valid scene whose insertion is impossible (found when the particles are placed): a
  // simple cubic lattice of 520 particles does not fit in 8.5 x 8 x 8 d
  text.replace(text.find("size = [8, 8, 8]"), 16, "size = [8.5, 8, 8]");
  text.replace(text.find("kind = \"random\""), 15, "kind = \"lattice\"");
  text.replace(text.find("phi = 0.2"), 9, "phi = 0.5");
  const auto s = cgcm::scene::parse_scene(text, "tiny.toml");
  EXPECT_ANY_THROW((void)cgcm::app::run_scene(s, {dir, false, false}));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
