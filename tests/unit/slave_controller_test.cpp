// The slave station's safety logic (SlaveController) and its simulated hydraulic arm
// (SimSlaveDriver): the state machine idle / armed / engaged / holding / estopped, refusal of
// jumps on resume, the command-timeout hold, the limits on every set-point whatever commands
// arrive, the first-order lag of the sim driver, and allocation-free cycles.
#include "slave_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "sim_slave_driver.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "test_robots.hpp"

namespace teleop::slave {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr double kDt = 0.01;  // the seed's 10 ms cycle

const kin::ChainModel& titanModel() { return test::titan().model; }
const kin::JointVector& titanQ0() { return test::titan().initial_q; }

kin::Transform eePose(const kin::JointVector& q) {
  kin::ChainData data(titanModel());
  kin::forwardKinematics(titanModel(), q, data);
  return data.base_T_ee();
}

kin::Transform shifted(const kin::Transform& pose, const Eigen::Vector3d& offset) {
  kin::Transform out = pose;
  out.translation() += offset;
  return out;
}

/// A controller with the default station settings, as a deployment without overrides gives.
struct Fixture {
  config::SlaveStationConfig config;
  SlaveController controller;
  kin::JointVector q_setpoint;
  std::int64_t now_ns = 1'000'000 * kMs;

  Fixture() : controller(titanModel(), config, titanQ0()), q_setpoint(titanQ0()) {}

  /// Advances the clock one cycle and runs update().
  void cycle(double dt = kDt) {
    now_ns += static_cast<std::int64_t>(std::llround(dt * 1e9));
    controller.update(now_ns, dt, q_setpoint);
  }
  CommandOutcome command(const kin::Transform& target, bool mapper_engaged = true) {
    return controller.onCommand(target, mapper_engaged, now_ns);
  }
  /// engage, then a command at the set-point EE: the normal start of a session.
  void engageAtEe() {
    controller.engage();
    ASSERT_EQ(controller.state(), SlaveState::kArmed);
    ASSERT_EQ(command(controller.setpointPose()), CommandOutcome::kFollowed);
    ASSERT_EQ(controller.state(), SlaveState::kEngaged);
  }
};

double positionError(const kin::Transform& a, const kin::Transform& b) {
  return (a.translation() - b.translation()).norm();
}

TEST(SlaveController, StartsIdleAtItsInitialPose) {
  Fixture f;
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  EXPECT_STREQ(toString(SlaveState::kIdle), "idle");
  EXPECT_LT((f.controller.setpointPose().matrix() - eePose(titanQ0()).matrix()).cwiseAbs().maxCoeff(), 1e-15);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, titanQ0());
}

TEST(SlaveController, IdleIgnoresCommands) {
  Fixture f;
  const kin::Transform near = shifted(f.controller.setpointPose(), {0.001, 0, 0});
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(f.command(near), CommandOutcome::kIgnored);
    f.cycle();
    EXPECT_EQ(f.q_setpoint, titanQ0());
  }
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  EXPECT_EQ(f.controller.refusedJumps(), 0u);
}

TEST(SlaveController, ArmedEngagesOnlyOnACommandNearItsEe) {
  Fixture f;
  f.controller.engage();
  ASSERT_EQ(f.controller.state(), SlaveState::kArmed);
  const double jump = f.config.max_resume_jump_m;
  const kin::Transform ee = f.controller.setpointPose();
  // Far: refused, counted, and nothing moves.
  for (const Eigen::Vector3d& offset :
       {Eigen::Vector3d(1.1 * jump, 0, 0), Eigen::Vector3d(0, 0, -2 * jump), Eigen::Vector3d(0.3, 0.2, 0.1)}) {
    EXPECT_EQ(f.command(shifted(ee, offset)), CommandOutcome::kRefusedJump);
    EXPECT_EQ(f.controller.state(), SlaveState::kArmed);
    for (int i = 0; i < 5; ++i) {
      f.cycle();
      EXPECT_EQ(f.q_setpoint, titanQ0());
    }
  }
  EXPECT_EQ(f.controller.refusedJumps(), 3u);
  // Clutched out: ignored, not refused.
  EXPECT_EQ(f.command(ee, false), CommandOutcome::kIgnored);
  EXPECT_EQ(f.controller.refusedJumps(), 3u);
  // Near (within max_resume_jump_m): followed, engaged.
  const kin::Transform near = shifted(ee, Eigen::Vector3d(0.6, 0.0, -0.5).normalized() * (0.9 * jump));
  EXPECT_EQ(f.command(near), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
  // Then it moves toward the target: the EE error shrinks.
  const double initial_error = positionError(f.controller.setpointPose(), near);
  for (int i = 0; i < 100; ++i) {
    f.command(near);
    f.cycle();
  }
  EXPECT_NE(f.q_setpoint, titanQ0());
  EXPECT_LT(positionError(f.controller.setpointPose(), near), 0.5 * initial_error);
}

TEST(SlaveController, EngagedFollowsFarCommandsButClutchOutDoesNotMoveTheTarget) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform ee = f.controller.setpointPose();
  // Once engaged, the mapper's stream moves the target freely (no jump check).
  const kin::Transform far = shifted(ee, {0.05, 0.0, 0.0});
  EXPECT_EQ(f.command(far), CommandOutcome::kFollowed);
  EXPECT_LT(positionError(f.controller.target(), far), 1e-15);
  // A clutched-out command (mapper not engaged) is ignored.
  EXPECT_EQ(f.command(shifted(ee, {0.0, 0.3, 0.0}), false), CommandOutcome::kIgnored);
  EXPECT_LT(positionError(f.controller.target(), far), 1e-15);
}

TEST(SlaveController, EstopLatchesUntilReset) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform target = shifted(f.controller.setpointPose(), {0.0, 0.04, 0.02});
  for (int i = 0; i < 20; ++i) {
    f.command(target);
    f.cycle();
  }
  ASSERT_NE(f.q_setpoint, titanQ0());  // moving
  f.controller.estop();
  EXPECT_EQ(f.controller.state(), SlaveState::kEstopped);
  const kin::JointVector frozen = f.q_setpoint;
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(f.command(target), CommandOutcome::kIgnored);
    if (i == 5) f.controller.engage();
    if (i == 10) f.controller.disengage();
    if (i == 15) f.controller.estop();
    f.cycle();
    EXPECT_EQ(f.q_setpoint, frozen) << "cycle " << i;
    EXPECT_EQ(f.controller.state(), SlaveState::kEstopped) << "cycle " << i;
  }
  f.controller.reset();
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, frozen);
  EXPECT_EQ(f.command(target), CommandOutcome::kIgnored);
  // After reset it starts over: arm, then resume only at the EE where it stopped.
  f.controller.engage();
  EXPECT_EQ(f.controller.state(), SlaveState::kArmed);
  EXPECT_EQ(f.command(shifted(f.controller.setpointPose(), {0.0, -0.1, 0.0})), CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
  // Reset outside an e-stop changes nothing.
  f.controller.reset();
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

TEST(SlaveController, DisengageReturnsToIdleAndHolds) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform target = shifted(f.controller.setpointPose(), {0.03, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) {
    f.command(target);
    f.cycle();
  }
  f.controller.disengage();
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  const kin::JointVector held = f.q_setpoint;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(f.command(target), CommandOutcome::kIgnored);
    f.cycle();
    EXPECT_EQ(f.q_setpoint, held);
  }
}

TEST(SlaveController, StoppedCommandStreamHolds) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  // A stream moving the target at 5 cm/s for 0.5 s.
  std::int64_t last_command_ns = 0;
  for (int i = 1; i <= 50; ++i) {
    last_command_ns = f.now_ns;
    f.command(shifted(start, {0.0005 * i, 0.0, 0.0}));
    f.cycle();
    ASSERT_EQ(f.controller.state(), SlaveState::kEngaged);
  }
  const auto timeout_ns = static_cast<std::int64_t>(f.config.command_timeout_s * 1e9);
  // The stream stops. Until the timeout passes the slave keeps converging on the last target.
  int cycles = 0;
  while (f.now_ns + kMs <= last_command_ns + timeout_ns) {
    f.cycle(0.001);
    ASSERT_EQ(f.controller.state(), SlaveState::kEngaged) << (f.now_ns - last_command_ns) << " ns after";
    ++cycles;
  }
  EXPECT_GT(cycles, 0);
  EXPECT_EQ(f.controller.timeouts(), 0u);
  // First cycle beyond the timeout: hold where it is.
  const kin::JointVector before = f.q_setpoint;
  f.cycle(0.001);
  ASSERT_GT(f.now_ns - last_command_ns, timeout_ns);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_STREQ(toString(f.controller.state()), "holding");
  EXPECT_EQ(f.controller.timeouts(), 1u);
  EXPECT_EQ(f.q_setpoint, before);
  // While holding the set-point does not change, however long it waits.
  for (int i = 0; i < 200; ++i) {
    f.cycle();
    ASSERT_EQ(f.q_setpoint, before);
  }
  EXPECT_EQ(f.controller.timeouts(), 1u);
  // Resuming: the old stream's next target is farther than max_resume_jump_m: refused.
  EXPECT_EQ(f.command(shifted(start, {0.05, 0.0, 0.0})), CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, before);
  // A stream that starts at the EE (the mapper re-anchored) resumes.
  EXPECT_EQ(f.command(shifted(f.controller.setpointPose(), {0.001, 0.0, 0.0})), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

// Joint configurations where the Titan's Jacobian is (near) singular (docs/kinematics.md).
kin::JointVector singularConfiguration(std::mt19937& rng) {
  const kin::JointVector q_min = titanModel().positionMin();
  const kin::JointVector q_max = titanModel().positionMax();
  kin::JointVector q(6);
  for (int j = 0; j < 6; ++j) q[j] = std::uniform_real_distribution<double>(q_min[j], q_max[j])(rng);
  switch (rng() % 3) {
    case 0: q[4] = (rng() % 2 ? 1.0 : -1.0) * M_PI / 2; break;  // wrist axes aligned
    case 1: q[2] = -0.136; break;                                // elbow singularity
    default: q.setZero(); break;                                 // outstretched
  }
  return q;
}

kin::Transform randomPose(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  kin::Transform pose = kin::Transform::Identity();
  pose.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * reach;
  return pose;
}

/// A target the mapper might send, or one it should never send.
kin::Transform randomTarget(std::mt19937& rng, const SlaveController& controller) {
  const kin::JointVector q_min = titanModel().positionMin();
  const kin::JointVector q_max = titanModel().positionMax();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (rng() % 7) {
    case 0: {  // a small step from the set-point (what a real stream looks like)
      return shifted(controller.setpointPose(), Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.002);
    }
    case 1: return randomPose(rng, 2.5);  // anywhere around the arm, any orientation
    case 2: return eePose(singularConfiguration(rng));
    case 3: {  // unreachable: far beyond the 2 m reach
      kin::Transform pose = randomPose(rng, 1.0);
      pose.translation() = pose.translation().normalized() * (4.0 + 20.0 * std::abs(u(rng)));
      return pose;
    }
    case 4: {  // reachable: FK of a random configuration inside the limits
      kin::JointVector q(6);
      for (int j = 0; j < 6; ++j) q[j] = std::uniform_real_distribution<double>(q_min[j], q_max[j])(rng);
      return eePose(q);
    }
    case 5: {  // the current target shifted a lot (a jump in the stream)
      return shifted(controller.target(), Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5);
    }
    default: {  // garbage the station should have filtered: the controller must survive it too
      kin::Transform pose = controller.setpointPose();
      pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
      return pose;
    }
  }
}

// Whatever arrives, every set-point is finite, inside the position limits, at most
// velocity_max * dt per joint from the previous one, and moves only while engaged.
TEST(SlaveController, PropertySetpointsStayFiniteInsideLimitsAndRateLimited) {
  const kin::JointVector q_min = titanModel().positionMin();
  const kin::JointVector q_max = titanModel().positionMax();
  const kin::JointVector v_max = titanModel().velocityMax();
  long engaged_cycles = 0;
  long limited_cycles = 0;
  long moved_cycles = 0;
  int holds = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Fixture f;
    f.engageAtEe();
    kin::JointVector previous = f.q_setpoint;
    int silent_cycles = 0;  // a stretch without commands (stream gap)
    for (int cycle = 0; cycle < 300; ++cycle) {
      const double roll = u01(rng);
      if (roll < 0.02) f.controller.estop();
      else if (roll < 0.05) f.controller.reset();
      else if (roll < 0.10) f.controller.engage();
      else if (roll < 0.11) f.controller.disengage();
      ASSERT_EQ(f.q_setpoint, previous) << "state changes must not move the set-point";
      if (silent_cycles > 0) {
        --silent_cycles;
      } else if (u01(rng) < 0.03) {
        silent_cycles = 5 + static_cast<int>(rng() % 40);  // 50-450 ms: often past the timeout
      } else {
        f.command(randomTarget(rng, f.controller), u01(rng) > 0.05);
      }
      const double dt = 0.002 + 0.018 * u01(rng);
      f.cycle(dt);
      const kin::JointVector& q = f.q_setpoint;
      ASSERT_EQ(q.size(), 6);
      ASSERT_TRUE(q.allFinite()) << "seed " << seed << " cycle " << cycle;
      for (int j = 0; j < 6; ++j) {
        ASSERT_GE(q[j], q_min[j]) << "seed " << seed << " cycle " << cycle << " joint " << j;
        ASSERT_LE(q[j], q_max[j]) << "seed " << seed << " cycle " << cycle << " joint " << j;
        ASSERT_LE(std::abs(q[j] - previous[j]), v_max[j] * dt * (1.0 + 1e-12))
            << "seed " << seed << " cycle " << cycle << " joint " << j;
      }
      if (f.controller.state() != SlaveState::kEngaged) {
        ASSERT_EQ(q, previous) << "moved while " << toString(f.controller.state());
      } else {
        ++engaged_cycles;
      }
      if (q != previous) ++moved_cycles;
      if (f.controller.state() == SlaveState::kHolding) ++holds;
      // The reported set-point pose is the FK of the set-point handed out.
      ASSERT_LT((f.controller.setpointPose().matrix() - eePose(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
      previous = q;
    }
    limited_cycles += static_cast<long>(f.controller.velocityLimitedCycles());
  }
  // The random sequences did exercise what they claim to.
  EXPECT_GT(engaged_cycles, 5000);
  EXPECT_GT(moved_cycles, 2500);
  EXPECT_GT(limited_cycles, 1000);
  EXPECT_GT(holds, 0);
}

TEST(SlaveController, VelocityLimitKeepsTheStepDirection) {
  // A far target: the IK step is cut to the velocity limit as a whole, so the set-point moves
  // along the IK's direction, with at least one joint at exactly its limit.
  Fixture f;
  f.engageAtEe();
  const kin::JointVector v_max = titanModel().velocityMax();
  f.command(shifted(f.controller.setpointPose(), {-0.4, 0.3, 0.2}));
  const kin::JointVector before = f.q_setpoint;
  f.cycle();
  ASSERT_EQ(f.controller.velocityLimitedCycles(), 1u);
  const kin::JointVector step = f.q_setpoint - before;
  double max_ratio = 0.0;
  for (int j = 0; j < 6; ++j) max_ratio = std::max(max_ratio, std::abs(step[j]) / (v_max[j] * kDt));
  EXPECT_NEAR(max_ratio, 1.0, 1e-12);
}

TEST(SlaveController, UpdateDoesNotAllocate) {
  Fixture f;
  SimSlaveDriver driver(titanModel(), titanQ0(), f.config.time_constant_s);
  kin::JointVector q(6), qdot(6);
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  test::AllocationScope scope;
  for (int i = 0; i < 300; ++i) {
    if (i < 100 || i > 150) f.command(shifted(start, {0.0, 0.0002 * i, 0.0}));  // gap: hold
    if (i == 200) f.controller.estop();
    if (i == 210) f.controller.reset();
    if (i == 220) f.controller.engage();
    f.cycle();
    driver.command(f.q_setpoint, kDt);
    driver.read(q, qdot);
  }
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_GE(f.controller.timeouts(), 1u);
}

TEST(SimSlaveDriver, SmallStepFollowsTheFirstOrderLag) {
  // Small enough that the rate limit never cuts in: q(t) = q_set + (q0 - q_set) exp(-t / tau).
  const double tau = 0.03;
  const kin::JointVector q0 = titanQ0();
  kin::JointVector q_set = q0;
  for (int j = 0; j < 6; ++j) q_set[j] += (j % 2 ? -1.0 : 1.0) * 0.002 * (j + 1);
  SimSlaveDriver driver(titanModel(), q0, tau);
  kin::JointVector q(6), qdot(6), q_previous = q0;
  driver.read(q, qdot);
  EXPECT_EQ(q, q0);
  EXPECT_EQ(qdot, kin::JointVector::Zero(6));
  for (int k = 1; k <= 50; ++k) {
    driver.command(q_set, kDt);
    driver.read(q, qdot);
    const double decay = std::exp(-k * kDt / tau);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(q[j], q_set[j] + (q0[j] - q_set[j]) * decay, 1e-12) << "k " << k << " joint " << j;
      EXPECT_NEAR(qdot[j], (q[j] - q_previous[j]) / kDt, 1e-9);
    }
    q_previous = q;
  }
  // After ~17 time constants it is there.
  EXPECT_LT((q - q_set).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(SimSlaveDriver, LargeStepIsRateLimitedWithoutOvershoot) {
  const kin::JointVector v_max = titanModel().velocityMax();
  for (double tau : {0.0, 0.03, 0.2}) {
    const kin::JointVector q0 = titanQ0();
    kin::JointVector q_set = q0;
    q_set << 1.0, 1.2, -1.5, -1.0, 1.0, -2.5;  // inside the limits, far from q0
    SimSlaveDriver driver(titanModel(), q0, tau);
    kin::JointVector q(6), qdot(6), q_previous = q0;
    bool saturated = false;
    for (int k = 0; k < 2000; ++k) {
      driver.command(q_set, kDt);
      driver.read(q, qdot);
      for (int j = 0; j < 6; ++j) {
        ASSERT_LE(std::abs(qdot[j]), v_max[j] * (1.0 + 1e-12)) << "tau " << tau << " joint " << j;
        ASSERT_LE(std::abs(q[j] - q_previous[j]), v_max[j] * kDt * (1.0 + 1e-12));
        // Moves toward the set-point and never past it.
        ASSERT_LE(std::abs(q_set[j] - q[j]), std::abs(q_set[j] - q_previous[j]) + 1e-15);
        ASSERT_GE((q_set[j] - q[j]) * (q_set[j] - q0[j]), -1e-15) << "overshoot, joint " << j;
        saturated = saturated || std::abs(std::abs(qdot[j]) - v_max[j]) < 1e-9;
      }
      q_previous = q;
    }
    EXPECT_TRUE(saturated) << "tau " << tau << ": the step should hit the velocity limit";
    EXPECT_LT((q - q_set).cwiseAbs().maxCoeff(), 1e-9) << "tau " << tau;
  }
}

TEST(SimSlaveDriver, WithoutLagASmallStepIsReachedInOneCycle) {
  const kin::JointVector q0 = titanQ0();
  kin::JointVector q_set = q0;
  q_set[0] += 0.001;  // below 40 deg/s * 10 ms = 7 mrad
  SimSlaveDriver driver(titanModel(), q0, 0.0);
  kin::JointVector q(6), qdot(6);
  driver.command(q_set, kDt);
  driver.read(q, qdot);
  EXPECT_EQ(q, q_set);
  EXPECT_NEAR(qdot[0], 0.1, 1e-12);
}

}  // namespace
}  // namespace teleop::slave
