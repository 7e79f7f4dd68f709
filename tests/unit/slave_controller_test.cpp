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
#include <vector>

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

  // The station runs update() every cycle from its start; the first one has no elapsed time.
  Fixture() : controller(titanModel(), config, titanQ0()), q_setpoint(titanQ0()) { controller.update(now_ns, q_setpoint); }

  /// Advances the clock one cycle and runs update().
  void cycle(double dt = kDt) {
    now_ns += static_cast<std::int64_t>(std::llround(dt * 1e9));
    controller.update(now_ns, q_setpoint);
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

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

kin::Transform rotated(const kin::Transform& pose, const Eigen::Vector3d& axis, double angle_rad) {
  kin::Transform out = pose;
  out.linear() = pose.linear() * rotationAbout(axis, angle_rad);
  return out;
}

TEST(SlaveController, FarTargetWhileEngagedHoldsInsteadOfFollowing) {
  // 0.3 m in one command: far beyond what the EE speed bound allows (0.25 m/s with a 0.1 s
  // burst, 25 mm). The slave does not go there at its velocity limits: it holds and says why.
  Fixture f;
  f.engageAtEe();
  const kin::Transform ee = f.controller.setpointPose();
  const kin::JointVector before = f.q_setpoint;
  f.cycle();
  EXPECT_EQ(f.command(shifted(ee, {0.0, 0.3, 0.0})), CommandOutcome::kRefusedUnsafe);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kTooFast);
  EXPECT_STREQ(toString(f.controller.holdReason()), "target_too_fast");
  EXPECT_EQ(f.controller.unsafeCommands(), 1u);
  for (int i = 0; i < 50; ++i) {
    EXPECT_NE(f.command(shifted(ee, {0.0, 0.3, 0.0})), CommandOutcome::kFollowed);
    f.cycle();
    ASSERT_EQ(f.q_setpoint, before) << "cycle " << i;
  }
  // It waits to be re-anchored: a stream that starts at its EE resumes.
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
  // A clutched-out command (mapper not engaged) is ignored, whatever it says.
  EXPECT_EQ(f.command(shifted(ee, {0.0, 0.3, 0.0}), false), CommandOutcome::kIgnored);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

TEST(SlaveController, TargetSpeedIsBoundedOverRealTime) {
  // A stream at 0.2 m/s (below the 0.25 m/s bound) is followed for as long as it lasts; one at
  // 0.4 m/s outruns the bound once the burst allowance (0.25 * 0.1 = 25 mm) is spent: at
  // 0.15 m/s of excess that is after about 0.17 s.
  for (const double speed : {0.2, 0.4}) {
    Fixture f;
    f.config.max_tracking_error_m = 10.0;  // judge the speed bound alone
    SlaveController controller(titanModel(), f.config, titanQ0());
    controller.update(f.now_ns, f.q_setpoint);
    controller.engage();
    const kin::Transform start = controller.setpointPose();
    ASSERT_EQ(controller.onCommand(start, true, f.now_ns), CommandOutcome::kFollowed);
    int followed = 0;
    for (int i = 1; i <= 100; ++i) {  // 1 s at 100 Hz
      f.now_ns += 10 * kMs;
      const CommandOutcome outcome = controller.onCommand(shifted(start, {0.0, 0.0, speed * 0.01 * i}), true, f.now_ns);
      controller.update(f.now_ns, f.q_setpoint);
      if (outcome != CommandOutcome::kFollowed) break;
      ++followed;
    }
    if (speed < f.config.max_ee_speed_m_s) {
      EXPECT_EQ(followed, 100) << speed << " m/s";
    } else {
      EXPECT_GE(followed, 14) << speed << " m/s";
      EXPECT_LE(followed, 19) << speed << " m/s";
      EXPECT_EQ(controller.holdReason(), HoldReason::kTooFast);
    }
  }
}

TEST(SlaveController, RotationIsBoundedAndCheckedOnResume) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform ee = f.controller.setpointPose();
  // 150 degrees in one command at the EE's own position: the angular bound (1 rad/s, 0.1 rad
  // burst) refuses it.
  EXPECT_EQ(f.command(rotated(ee, {0.3, 1.0, 0.2}, 150.0 * M_PI / 180.0)), CommandOutcome::kRefusedUnsafe);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kTooFast);
  // Holding: the same rotated target at the same position does not resume it (position alone
  // would have let it); a target within max_resume_angle_rad does.
  EXPECT_EQ(f.command(rotated(f.controller.setpointPose(), {0.3, 1.0, 0.2}, 150.0 * M_PI / 180.0)),
            CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.command(rotated(f.controller.setpointPose(), {1.0, 0.0, 0.0}, 2.0 * f.config.max_resume_angle_rad)),
            CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(f.command(rotated(f.controller.setpointPose(), {1.0, 0.0, 0.0}, 0.5 * f.config.max_resume_angle_rad)),
            CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

TEST(SlaveController, TargetOutsideTheWorkspaceHolds) {
  Fixture f;
  f.config.workspace_min_m = {0.2, -1.6, 0.3};  // a floor 7 cm below the start EE (z = 0.37 m)
  SlaveController controller(titanModel(), f.config, titanQ0());
  controller.update(f.now_ns, f.q_setpoint);
  controller.engage();
  const kin::Transform start = controller.setpointPose();
  ASSERT_EQ(controller.onCommand(start, true, f.now_ns), CommandOutcome::kFollowed);
  CommandOutcome outcome = CommandOutcome::kFollowed;
  double z = start.translation().z();
  for (int i = 0; i < 300 && outcome == CommandOutcome::kFollowed; ++i) {  // down at 5 cm/s
    f.now_ns += 10 * kMs;
    z -= 0.0005;
    outcome = controller.onCommand(shifted(start, {0.0, 0.0, z - start.translation().z()}), true, f.now_ns);
    controller.update(f.now_ns, f.q_setpoint);
  }
  EXPECT_EQ(outcome, CommandOutcome::kRefusedUnsafe);
  EXPECT_EQ(controller.holdReason(), HoldReason::kOutsideWorkspace);
  EXPECT_LT(z, 0.3);
  EXPECT_GT(z, 0.3 - 0.001);
  EXPECT_GE(controller.target().translation().z(), 0.3);
}

TEST(SlaveController, AnotherCommandWriterMustStartAtTheEe) {
  Fixture f;
  f.engageAtEe();
  f.controller.onWriterChange();
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kNewWriter);
  EXPECT_EQ(f.command(shifted(f.controller.setpointPose(), {0.02, 0.0, 0.0})), CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
}

TEST(SlaveController, EstopStopsWhereTheArmIs) {
  Fixture f;
  f.engageAtEe();
  kin::JointVector measured = f.q_setpoint;
  measured[1] += 0.01;  // the arm lags its set-point
  f.controller.estop(measured);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, measured);
  // A measurement outside the limits is clamped into them; a non-finite one is not used.
  kin::JointVector outside = measured;
  outside[0] = 100.0;
  f.controller.estop(outside);
  f.cycle();
  EXPECT_EQ(f.q_setpoint[0], titanModel().positionMax()[0]);
  kin::JointVector garbage = measured;
  garbage[2] = std::numeric_limits<double>::quiet_NaN();
  const kin::JointVector held = f.q_setpoint;
  f.controller.estop(garbage);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, held);
}

// A flood: cycles 10 us apart (a command per cycle, as a station without a rate ceiling would
// run them). Each step is bounded by the real elapsed time, so over every 20 ms window no joint
// moves faster than its velocity limit, however many cycles the window holds.
TEST(SlaveController, FloodOfCyclesNeverExceedsTheVelocityLimitOverRealTime) {
  Fixture f;
  f.config.max_tracking_error_m = 10.0;
  SlaveController controller(titanModel(), f.config, titanQ0());
  controller.update(f.now_ns, f.q_setpoint);
  controller.engage();
  const kin::Transform start = controller.setpointPose();
  ASSERT_EQ(controller.onCommand(start, true, f.now_ns), CommandOutcome::kFollowed);
  const kin::JointVector v_max = titanModel().velocityMax();
  constexpr std::int64_t kStepNs = 10'000;  // 10 us
  constexpr int kCycles = 20'000;           // 200 ms
  std::vector<kin::JointVector> history;
  history.reserve(kCycles);
  const kin::Transform target = shifted(start, {0.0, 0.02, 0.0});  // needs the joints at their limits
  for (int i = 0; i < kCycles; ++i) {
    f.now_ns += kStepNs;
    controller.onCommand(target, true, f.now_ns);
    controller.update(f.now_ns, f.q_setpoint);
    history.push_back(f.q_setpoint);
  }
  ASSERT_GT(controller.velocityLimitedCycles(), 100u);
  constexpr int kWindow = 2000;  // 20 ms
  double worst_ratio = 0.0;
  for (int i = kWindow; i < kCycles; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double speed = std::abs(history[i][j] - history[i - kWindow][j]) / (kWindow * kStepNs * 1e-9);
      worst_ratio = std::max(worst_ratio, speed / v_max[j]);
    }
  }
  EXPECT_LE(worst_ratio, 1.0 + 1e-9);
  EXPECT_GT(worst_ratio, 0.5);  // it did move fast: the bound is what held it
}

TEST(SlaveController, TimeoutRunsOnTheInjectedMonotonicClock) {
  // The controller knows only the time it is given (the station gives it steady_clock): a wall
  // clock stepped back an hour cannot keep it "engaged" without commands.
  Fixture f;
  f.engageAtEe();
  const std::int64_t timeout_ns = f.config.command_timeout.count();
  f.now_ns += timeout_ns + kMs;
  f.controller.update(f.now_ns, f.q_setpoint);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kTimeout);
}

TEST(SlaveController, EstopLatchesUntilReset) {
  Fixture f;
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  const kin::Transform target = shifted(start, {0.0, 0.01, 0.005});
  for (int i = 1; i <= 20; ++i) {
    f.command(shifted(start, {0.0, 0.0005 * std::min(i, 20), 0.00025 * std::min(i, 20)}));
    f.cycle();
  }
  ASSERT_NE(f.q_setpoint, titanQ0());  // moving
  f.controller.estop(f.q_setpoint);
  EXPECT_EQ(f.controller.state(), SlaveState::kEstopped);
  const kin::JointVector frozen = f.q_setpoint;
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(f.command(target), CommandOutcome::kIgnored);
    if (i == 5) f.controller.engage();
    if (i == 10) f.controller.disengage();
    if (i == 15) f.controller.estop(f.q_setpoint);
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
  const auto timeout_ns = f.config.command_timeout.count();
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
  switch (rng() % 11) {
    case 0: {  // a small step from the set-point (a stream that starts or resumes at the EE)
      return shifted(controller.setpointPose(), Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.002);
    }
    case 7:
    case 8:
    case 9:
    case 10: {  // the next sample of a stream: a few mm from the current target
      return shifted(controller.target(), Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.003);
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
      if (roll < 0.02) f.controller.estop(f.q_setpoint);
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
      const std::int64_t before_ns = f.now_ns;
      f.cycle(0.002 + 0.018 * u01(rng));
      // The bound is the real (clock) time that passed, which the controller measures itself.
      const double dt = static_cast<double>(f.now_ns - before_ns) * 1e-9;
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
  EXPECT_GT(engaged_cycles, 3000);
  EXPECT_GT(moved_cycles, 2000);
  EXPECT_GT(limited_cycles, 100);
  EXPECT_GT(holds, 0);
}

TEST(SlaveController, VelocityLimitKeepsTheStepDirection) {
  // A target 18 mm away (inside the 25 mm burst allowance of the EE speed bound, so it is
  // followed): the IK step is cut to the velocity limit as a whole, so the set-point moves along
  // the IK's direction, with at least one joint at exactly its limit.
  Fixture f;
  f.engageAtEe();
  const kin::JointVector v_max = titanModel().velocityMax();
  ASSERT_EQ(f.command(shifted(f.controller.setpointPose(), {-0.012, 0.01, 0.008})), CommandOutcome::kFollowed);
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
    if (i == 200) f.controller.estop(f.q_setpoint);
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
