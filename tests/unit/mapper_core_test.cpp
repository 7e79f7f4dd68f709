// MapperCore: the mapper's rules without DDS. Engage only while the operator's engage is in
// force (disengage and e-stop end it; a forged or real "slave holding" cannot re-engage it),
// e-stop until reset, anchoring only on a fresh slave state, re-anchoring (no target jump) after
// a master timeout, a writer change and a scale change, master jumps beyond its velocity limits
// rejected, scale range, and allocation-free samples.
#include "mapper_core.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "allocation_counter.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "test_robots.hpp"

namespace teleop::mapper {
namespace {

constexpr std::int64_t kMs = 1'000'000;

/// A mapper core with a master streaming at 100 Hz from the WAM's initial pose and a live slave.
struct Fixture {
  MapperCoreParams params;
  MapperCore core;
  kin::JointVector q_master = test::wam().initial_q;
  std::int64_t mono_ns = 10'000 * kMs;
  std::int64_t wall_ns = 1'700'000'000'000 * kMs;
  double time_s = 0.0;
  mapping::MappingOutput output;

  Fixture() : core(test::wam().model, test::titan().model, params) {}

  /// Advances 10 ms, feeds a slave sample (unless `slave_alive` is false), then the master
  /// sample q_master; returns the outcome.
  MasterOutcome cycle(bool slave_alive = true, bool new_writer = false) {
    mono_ns += 10 * kMs;
    wall_ns += 10 * kMs;
    time_s += 0.01;
    if (slave_alive) core.onSlaveSample(test::titan().initial_q, mono_ns);
    core.tick(mono_ns);
    return core.onMasterSample(q_master, time_s, mono_ns, new_writer, output);
  }
  /// Moves master joint 0 by `delta` rad (a slow, allowed motion when small).
  void moveMaster(double delta) { q_master[0] += delta; }

  kin::Transform slaveEe() const {
    kin::ChainData data(test::titan().model);
    kin::forwardKinematics(test::titan().model, test::titan().initial_q, data);
    return data.base_T_ee();
  }
};

/// A Fixture one cycle after the operator's engage: the normal start of a session.
struct EngagedFixture : Fixture {
  EngagedFixture() {
    core.engage();
    cycle();
  }
};

TEST(MapperCore, EngagesOnlyOnTheOperatorsEngageAndAnchorsAtTheSlave) {
  Fixture f;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
    EXPECT_FALSE(f.output.movesSlave());  // disengaged commands: the slave ignores them
  }
  EXPECT_FALSE(f.core.engaged());
  f.core.engage();
  EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
  EXPECT_TRUE(f.core.engaged());
  EXPECT_TRUE(f.output.movesSlave());
  EXPECT_LT((f.output.slave_base_T_target.translation() - f.slaveEe().translation()).norm(), 1e-12);
  EXPECT_EQ(f.core.anchors(), 1u);
}

TEST(MapperCore, SlaveHoldingDoesNotOverrideTheOperatorsClutchOut) {
  // The slave times out to holding after a disengage; its status (or a forged one) must not make
  // the mapper engage again on its own.
  EngagedFixture f;
  ASSERT_TRUE(f.core.engaged());
  f.core.disengage();
  EXPECT_FALSE(f.core.engaged());
  for (int i = 0; i < 3; ++i) {
    f.core.onSlaveHolding();
    f.cycle();
    EXPECT_FALSE(f.core.engaged());
    EXPECT_FALSE(f.output.movesSlave());
  }
  // While engaged, a holding slave is re-anchored at its pose.
  f.core.engage();
  f.cycle();
  ASSERT_TRUE(f.core.engaged());
  const std::uint64_t anchors = f.core.anchors();
  f.core.onSlaveHolding();
  f.cycle();
  EXPECT_EQ(f.core.anchors(), anchors + 1);
}

TEST(MapperCore, EstopEndsTheEngageAndRefusesItUntilReset) {
  EngagedFixture f;
  f.core.estop();
  EXPECT_TRUE(f.core.estopped());
  EXPECT_FALSE(f.core.engaged());
  f.core.engage();
  f.core.onSlaveHolding();
  for (int i = 0; i < 5; ++i) {
    f.cycle();
    EXPECT_FALSE(f.core.engaged());
  }
  f.core.reset();
  EXPECT_FALSE(f.core.engaged());  // reset alone does not engage
  f.core.engage();
  f.cycle();
  EXPECT_TRUE(f.core.engaged());
}

TEST(MapperCore, AnchorsOnlyOnAFreshSlaveState) {
  // A slave that died (or has not been discovered yet) leaves its last pose behind: never anchor
  // there. The engage stays in force and anchors once a live slave reports.
  Fixture f;
  f.cycle();  // one slave sample, then the slave falls silent
  const int stale_cycles = static_cast<int>(f.params.slave_state_max_age / std::chrono::milliseconds(10)) + 5;
  for (int i = 0; i < stale_cycles; ++i) f.cycle(false);
  f.core.engage();
  for (int i = 0; i < 20; ++i) {
    f.cycle(false);
    ASSERT_FALSE(f.core.engaged());
  }
  EXPECT_FALSE(f.output.movesSlave());
  f.cycle(true);
  EXPECT_TRUE(f.core.engaged());
}

TEST(MapperCore, MasterJumpBeyondItsVelocityLimitsIsRejected) {
  EngagedFixture f;
  const double v0 = test::wam().model.velocityMax()[0];
  // Within the limit (half of it over 10 ms): accepted.
  f.moveMaster(0.5 * v0 * 0.01);
  EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
  const kin::Transform target = f.core.lastTarget();
  // A jump of 0.3 rad in 10 ms: rejected, the target does not move.
  f.moveMaster(0.3);
  EXPECT_EQ(f.cycle(), MasterOutcome::kRejectedJump);
  EXPECT_EQ(f.core.rejectedJumps(), 1u);
  EXPECT_LT((f.core.lastTarget().translation() - target.translation()).norm(), 1e-15);
  // The master stays there: samples are jumps from the last accepted one until enough time has
  // passed for the velocity limits to allow the displacement; that sample re-anchors (no target
  // jump), and the stream goes on from there.
  int rejected = 1;
  while (f.cycle() == MasterOutcome::kRejectedJump) ++rejected;
  EXPECT_GE(rejected, 2);
  EXPECT_TRUE(f.output.movesSlave());
  EXPECT_LT((f.output.slave_base_T_target.translation() - target.translation()).norm(), 1e-9);
}

// The review's case: the jump check divided by the master's own wall-clock stamps, so a master
// with a skewed clock widened it about 30x. Now only arrival (monotonic) time counts: a master
// that tries 3x its velocity limit gets no more than the limit times the factor over any window,
// plus one burst, whatever it stamps.
TEST(MapperCore, MasterTravelIsBoundedOverArrivalTimeWhateverItsStamps) {
  EngagedFixture f;
  const double v0 = test::wam().model.velocityMax()[0];
  const double bound_per_s = v0 * f.params.master_jump_factor;
  const double burst = bound_per_s * std::chrono::duration<double>(f.params.master_jump_burst).count() +
                       MapperCore::kJumpSlackRad;
  std::vector<double> accepted_at_s{0.0};
  std::vector<double> position{f.q_master[0]};
  double last_accepted = f.q_master[0];
  for (int i = 1; i <= 100; ++i) {  // 1 s of samples, 10 ms apart
    f.q_master[0] = last_accepted + 3.0 * v0 * 0.01;
    f.wall_ns += 290 * kMs;  // its clock runs 30x fast: its stamps would allow 30x the travel
    if (f.cycle() == MasterOutcome::kRejectedJump) {
      f.q_master[0] = last_accepted;
      continue;
    }
    last_accepted = f.q_master[0];
    accepted_at_s.push_back(i * 0.01);
    position.push_back(last_accepted);
  }
  ASSERT_GT(position.size(), 10u);
  for (std::size_t a = 0; a < position.size(); ++a) {
    for (std::size_t b = a + 1; b < position.size(); ++b) {
      const double window = accepted_at_s[b] - accepted_at_s[a];
      EXPECT_LE(std::abs(position[b] - position[a]), bound_per_s * window + burst + 1e-12)
          << "over " << window << " s";
    }
  }
}

TEST(MapperCore, SamplesArrivingBunchedAfterAStallAreAccepted) {
  EngagedFixture f;
  const double v0 = test::wam().model.velocityMax()[0];
  for (int i = 0; i < 10; ++i) {
    f.moveMaster(0.3 * v0 * 0.01);
    ASSERT_EQ(f.cycle(), MasterOutcome::kCommand);
  }
  // Five samples of 10 ms each, at 30 % of the limit, arrive within 0.4 ms after a stall.
  f.mono_ns += 40 * kMs;
  for (int i = 0; i < 5; ++i) {
    f.moveMaster(0.3 * v0 * 0.01);
    f.time_s += 0.01;
    EXPECT_EQ(f.core.onMasterSample(f.q_master, f.time_s, f.mono_ns + i * kMs / 10, false, f.output),
              MasterOutcome::kCommand)
        << "bunched sample " << i;
  }
  EXPECT_EQ(f.core.rejectedJumps(), 0u);
}

TEST(MapperCore, ANewMasterWriterIsAReanchorNotAJump) {
  EngagedFixture f;
  const kin::Transform target = f.core.lastTarget();
  f.moveMaster(0.5);  // the restarted master is elsewhere
  EXPECT_EQ(f.cycle(true, true), MasterOutcome::kCommand);
  EXPECT_LT((f.output.slave_base_T_target.translation() - target.translation()).norm(), 1e-9);
  // It continues from there.
  f.moveMaster(0.001);
  EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
  EXPECT_GT((f.output.slave_base_T_target.translation() - target.translation()).norm(), 1e-5);
}

TEST(MapperCore, MasterTimeoutStopsCommandsAndResumesWithoutAJump) {
  EngagedFixture f;
  const kin::Transform target = f.core.lastTarget();
  f.mono_ns += 2 * f.params.master_timeout.count();
  f.wall_ns += 2 * f.params.master_timeout.count();
  f.core.tick(f.mono_ns);
  EXPECT_TRUE(f.core.masterTimedOut());
  EXPECT_EQ(f.core.masterTimeouts(), 1u);
  f.moveMaster(0.2);  // it moved while silent
  EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
  EXPECT_FALSE(f.core.masterTimedOut());
  EXPECT_LT((f.output.slave_base_T_target.translation() - target.translation()).norm(), 1e-9);
}

TEST(MapperCore, ScaleHasOneRangeAndChangesWithoutAJump) {
  EngagedFixture f;
  for (const double bad :
       {1e9, 1e300, 0.0, -1.0, mapping::kScaleMax * 1.01, mapping::kScaleMin * 0.99,
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(f.core.setScale(bad, 1.0)) << bad;
    EXPECT_FALSE(f.core.setScale(1.0, bad)) << bad;
  }
  EXPECT_EQ(f.core.refusedScales(), 16u);
  EXPECT_EQ(f.core.mappingParams().scale_translation, 1.0);
  const kin::Transform target = f.core.lastTarget();
  EXPECT_TRUE(f.core.setScale(mapping::kScaleMax, 1.0));
  EXPECT_EQ(f.cycle(), MasterOutcome::kCommand);
  EXPECT_LT((f.output.slave_base_T_target.translation() - target.translation()).norm(), 1e-12);
}

TEST(MapperCore, SamplesDoNotAllocate) {
  EngagedFixture f;
  test::AllocationScope scope;
  for (int i = 0; i < 200; ++i) {
    f.moveMaster(1e-4);
    if (i == 50) f.core.onSlaveHolding();
    if (i == 100) f.core.disengage();
    if (i == 120) f.core.engage();
    f.cycle();
  }
  EXPECT_EQ(scope.allocations(), 0);
}

}  // namespace
}  // namespace teleop::mapper
