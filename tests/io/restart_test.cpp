// Bit-exact restart through the checkpoint file: N steps, write checkpoint.h5, read it,
// dem::System::restore, M steps == N + M steps straight, bit for bit, contact history
// included, across neighbour-list rebuilds after the restart; frictional with and without
// cohesion. The plain constructor (a fresh rebuild) is shown NOT to be bit-exact.
#include <gtest/gtest.h>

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
