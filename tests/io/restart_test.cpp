// Bit-exact restart through the checkpoint file: N steps, write checkpoint.h5, read it,
// dem::System::restore, M steps == N + M steps straight, bit for bit, contact history
// included, across neighbour-list rebuilds after the restart; frictional with and without
// cohesion. The plain constructor (a fresh rebuild) is shown NOT to be bit-exact.
#include <gtest/gtest.h>

#include "solver/dem/shear.hpp"
#include "solver/io/checkpoint.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

using testing::bitwise_equal;

void expect_same_state(const dem::System& a, const dem::System& b) {
  const dem::Particles &p = a.particles(), &q = b.particles();
  EXPECT_TRUE(bitwise_equal(p.x, q.x));
  EXPECT_TRUE(bitwise_equal(p.v, q.v));
  EXPECT_TRUE(bitwise_equal(p.omega, q.omega));
  EXPECT_TRUE(bitwise_equal(p.force, q.force));
  EXPECT_TRUE(bitwise_equal(p.torque, q.torque));
  EXPECT_TRUE(bitwise_equal(p.id, q.id));
  EXPECT_TRUE(bitwise_equal(a.history().values, b.history().values));
  EXPECT_TRUE(bitwise_equal(a.history().active, b.history().active));
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
}

TEST(Restart, BitExactThroughTheCheckpointFile) {
  const auto dir = testing::scratch_dir();
  for (const auto cohesion : {dem::CohesionModel::none, dem::CohesionModel::plain}) {
    dem::SystemConfig cfg = testing::sample_config();
    cfg.effects.cohesion = cohesion;
    const std::size_t n_steps = 400, m_steps = 3000;
    dem::System straight(cfg, testing::sample_particles());
    straight.run(n_steps);
    write_checkpoint(dir / "restart.h5", make_checkpoint(straight, {"run", "", ""}), {true, false});
    const std::uint64_t rebuilds_at_n = straight.rebuilds();
    straight.run(m_steps);
    ASSERT_GT(straight.rebuilds(), rebuilds_at_n + 1) << "the test must cross rebuilds after the restart";
    ASSERT_GT(straight.history().n_active(), 0u) << "the test must carry tangential history";

    const Checkpoint c = read_checkpoint(dir / "restart.h5");
    dem::System restarted = dem::System::restore(cfg, system_state(c));
    restarted.run(m_steps);
    expect_same_state(straight, restarted);

    dem::System naive(cfg, c.particles);  // a fresh start from the same particles
    naive.run(m_steps);
    EXPECT_FALSE(bitwise_equal(straight.particles().x, naive.particles().x));
  }
}

// The same through a sheared box (Lees-Edwards): the checkpoint carries the image offset
// delta, which keeps growing after the restart and is wrapped at the next rebuilds.
TEST(Restart, BitExactWithShearThroughTheCheckpointFile) {
  const auto dir = testing::scratch_dir();
  dem::SystemConfig cfg = testing::sample_config();
  cfg.gravity = {};
  cfg.box.shear_rate = 3000.0;  // gamma_dot L_z = 0.9 m/s
  dem::Particles p = testing::sample_particles();
  dem::add_streaming_profile(p, cfg.box, true);
  const std::size_t n_steps = 400, m_steps = 3000;
  dem::System straight(cfg, std::move(p));
  straight.run(n_steps);
  write_checkpoint(dir / "sheared.h5", make_checkpoint(straight, {"run", "", ""}), {true, false});
  const double offset_at_n = straight.particles().shear.offset;
  const std::uint64_t rebuilds_at_n = straight.rebuilds();
  straight.run(m_steps);
  ASSERT_GT(straight.rebuilds(), rebuilds_at_n + 1);
  ASSERT_GT(straight.history().n_active(), 0u);

  const Checkpoint c = read_checkpoint(dir / "sheared.h5");
  EXPECT_EQ(c.particles.shear.offset, offset_at_n);
  EXPECT_GT(offset_at_n, 0.0);
  dem::System restarted = dem::System::restore(cfg, system_state(c));
  restarted.run(m_steps);
  expect_same_state(straight, restarted);
  EXPECT_EQ(straight.particles().shear.offset, restarted.particles().shear.offset);
  // without the offset the images sit elsewhere: not the same run
  Checkpoint lost = c;
  lost.particles.shear.offset = 0.0;
  dem::System wrong = dem::System::restore(cfg, system_state(lost));
  wrong.run(m_steps);
  EXPECT_FALSE(bitwise_equal(straight.particles().x, wrong.particles().x));
}

TEST(Restart, AnotherConfigurationIsRefused) {
  dem::SystemConfig cfg = testing::sample_config();
  dem::System s(cfg, testing::sample_particles());
  s.run(10);
  dem::SystemConfig other = cfg;
  other.safety = 0.25;  // a different dt
  EXPECT_THROW((void)dem::System::restore(other, s.save_state()), std::invalid_argument);
  dem::SystemState broken = s.save_state();
  broken.nl_first.pop_back();
  EXPECT_THROW((void)dem::System::restore(cfg, std::move(broken)), std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::io
