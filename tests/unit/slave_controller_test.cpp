// The slave station's safety logic (SlaveController): the state machine idle / armed / engaged /
// holding / estopped / fault, refusal of jumps on resume, the command-timeout hold, the EE travel
// budget (speed bounds over real time, resumes included), the set-point taken from the measured
// joints and the divergence fault, the limits on every set-point whatever commands arrive
// (position, velocity, acceleration over every window, no overshoot at a stop), and
// allocation-free cycles. The set-point's own motion limits: setpoint_limiter tests below.
#include "slave_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "bound_warnings.hpp"
#include "random_poses.hpp"
#include "setpoint_limiter.hpp"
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

/// One set-point with the (monotonic) time of the update that produced it.
struct Sample {
  std::int64_t t_ns;
  kin::JointVector q;
};

/// Largest |v_k - v_i| / (a_j (c_k - c_i)) over joints j and pairs of steps i < k whose middles
/// are at most max_window_s apart: v the velocity of a step (its displacement over its real
/// duration), c its middle. An acceleration within the limits gives <= 1 over every window.
double worstAccelerationRatio(const std::vector<Sample>& samples, const kin::JointVector& a,
                              double max_window_s) {
  std::vector<double> middle;
  std::vector<kin::JointVector> velocity;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double dt = static_cast<double>(samples[k].t_ns - samples[k - 1].t_ns) * 1e-9;
    if (!(dt > 0.0)) continue;
    middle.push_back(static_cast<double>(samples[k].t_ns + samples[k - 1].t_ns) * 0.5e-9);
    velocity.push_back((samples[k].q - samples[k - 1].q) / dt);
  }
  double worst = 0.0;
  for (std::size_t k = 1; k < velocity.size(); ++k) {
    for (std::size_t i = k; i-- > 0;) {
      const double window = middle[k] - middle[i];
      if (window > max_window_s) break;
      for (Eigen::Index j = 0; j < a.size(); ++j) {
        // 1e-12 rad/s: rounding of positions of about 1 rad over steps of 10 us.
        const double change = std::max(0.0, std::abs(velocity[k][j] - velocity[i][j]) - 1e-12 / window);
        worst = std::max(worst, change / (a[j] * window));
      }
    }
  }
  return worst;
}

/// Largest |q_k - q_i| / (v_max_j (t_k - t_i)) over joints and pairs at most max_window_s apart.
double worstVelocityRatio(const std::vector<Sample>& samples, const kin::JointVector& v_max,
                          double max_window_s) {
  double worst = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    for (std::size_t i = k; i-- > 0;) {
      const double window = static_cast<double>(samples[k].t_ns - samples[i].t_ns) * 1e-9;
      if (window > max_window_s) break;
      if (!(window > 0.0)) continue;
      for (Eigen::Index j = 0; j < v_max.size(); ++j) {
        worst = std::max(worst, std::abs(samples[k].q[j] - samples[i].q[j]) / (v_max[j] * window));
      }
    }
  }
  return worst;
}

/// A controller with the given station settings (the defaults of a deployment without overrides
/// unless changed), driving a kinematic arm: the measured joints are the previous set-point
/// unless the test moves them (a displaced or jammed arm).
struct Fixture {
  config::SlaveStationConfig config;
  SlaveController controller;
  kin::JointVector q_setpoint;
  kin::JointVector q_measured;
  std::int64_t now_ns = 1'000'000 * kMs;
  std::vector<Sample> history;
  bool arm_follows = true;  ///< false: the measured joints stay as the test set them

  explicit Fixture(const config::SlaveStationConfig& c = {}, const kin::JointVector& q_start = titanQ0())
      : config(c), controller(titanModel(), config, q_start), q_setpoint(q_start), q_measured(q_start) {
    // The station runs update() every cycle from its start; the first one has no elapsed time.
    controller.update(now_ns, q_measured, q_setpoint);
    history.push_back({now_ns, q_setpoint});
  }

  /// Advances the clock by dt and runs update() with the arm's joints.
  void cycle(double dt = kDt) {
    now_ns += static_cast<std::int64_t>(std::llround(dt * 1e9));
    controller.update(now_ns, q_measured, q_setpoint);
    if (arm_follows) q_measured = q_setpoint;
    history.push_back({now_ns, q_setpoint});
  }
  CommandOutcome command(const kin::Transform& target, bool mapper_engaged = true) {
    return controller.onCommand(target, mapper_engaged, now_ns);
  }
  /// engage, then a command at the set-point EE: the normal start of a session.
  void engageAtEe() {
    controller.engage(q_measured);
    ASSERT_EQ(controller.state(), SlaveState::kArmed);
    ASSERT_EQ(command(controller.setpointPose()), CommandOutcome::kFollowed);
    ASSERT_EQ(controller.state(), SlaveState::kEngaged);
  }
  /// Cycles until the set-point is at rest (at most `limit` cycles); false if it never was.
  bool cycleUntilAtRest(int limit = 1000, double dt = kDt) {
    for (int i = 0; i < limit; ++i) {
      cycle(dt);
      if (controller.setpointVelocity().isZero(0.0)) return true;
    }
    return false;
  }
};

/// `cycles` cycles of what must not end a latched stop: a command at the set-point EE every cycle,
/// ENGAGE, DISENGAGE and then `third` at cycles `every`, 2 `every` and 3 `every`. Expects each
/// command ignored and the state still `latched`, the set-point still `stopped`; true if so.
template <class Event>
bool staysLatched(Fixture& f, SlaveState latched, const kin::JointVector& stopped, int cycles, int every,
                  Event third) {
  bool held = true;
  for (int i = 0; i < cycles; ++i) {
    EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kIgnored);
    if (i == every) f.controller.engage(f.q_measured);
    if (i == 2 * every) f.controller.disengage();
    if (i == 3 * every) third();
    f.cycle();
    EXPECT_EQ(f.controller.state(), latched) << "cycle " << i;
    EXPECT_EQ(f.q_setpoint, stopped) << "cycle " << i;
    held = held && f.controller.state() == latched && f.q_setpoint == stopped;
  }
  return held;
}

double positionError(const kin::Transform& a, const kin::Transform& b) {
  return (a.translation() - b.translation()).norm();
}

/// The Titan's start pose moved by a few degrees on every joint (inside the limits).
kin::JointVector displacedPose() {
  kin::JointVector q = titanQ0();
  q << 0.2, 0.7, -1.5, 0.9, 0.1, -0.3;
  return q;
}

// ---- item 4: the set-point is the measured arm --------------------------------------------

TEST(SlaveController, StartsIdleAtTheMeasuredJointsNotTheRobotFilesPose) {
  const kin::JointVector displaced = displacedPose();
  ASSERT_GT((displaced - titanQ0()).cwiseAbs().maxCoeff(), 0.1);
  Fixture f({}, displaced);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  EXPECT_STREQ(toString(SlaveState::kIdle), "idle");
  EXPECT_EQ(f.q_setpoint, displaced);
  EXPECT_LT((f.controller.setpointPose().matrix() - eePose(displaced).matrix()).cwiseAbs().maxCoeff(), 1e-15);
  // Idle, armed and e-stopped for seconds: nothing drives it toward the robot file's pose.
  for (int i = 0; i < 300; ++i) {
    if (i == 100) f.controller.engage(f.q_measured);
    if (i == 200) f.controller.estop();
    f.cycle();
    ASSERT_EQ(f.q_setpoint, displaced) << "cycle " << i;
  }
  EXPECT_EQ(f.controller.faults(), 0u);
}

TEST(SlaveController, ResetAndEngageTakeTheSetpointFromTheMeasuredJoints) {
  Fixture f;
  f.arm_follows = false;
  // E-stopped, the arm sags (a hydraulic arm with its valves closed): far beyond the divergence
  // bound, but an e-stopped station watches nothing; RESET starts from where the arm is now.
  f.controller.estop();
  kin::JointVector sagged = titanQ0();
  sagged[1] -= 0.2;
  sagged[2] -= 0.1;
  f.q_measured = sagged;
  for (int i = 0; i < 50; ++i) f.cycle();
  EXPECT_EQ(f.q_setpoint, titanQ0());
  EXPECT_EQ(f.controller.state(), SlaveState::kEstopped);
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, sagged) << "reset must not drive the arm back";
  // Idle, the arm creeps by less than the divergence bound; ENGAGE starts from there too.
  kin::JointVector crept = sagged;
  crept[0] += 0.5 * f.config.max_joint_divergence_rad;
  f.q_measured = crept;
  f.cycle();
  EXPECT_EQ(f.q_setpoint, sagged);
  f.controller.engage(f.q_measured);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, crept);
  EXPECT_LT(positionError(f.controller.setpointPose(), eePose(crept)), 1e-12);
  // And a command at that EE resumes.
  EXPECT_EQ(f.command(eePose(crept)), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.faults(), 0u);
}

TEST(SlaveController, JammedJointLatchesAFaultThatOnlyResetClears) {
  // Engaged along a +y line at 5 cm/s (the azimuth joint turns); the azimuth joint stops moving
  // (a stuck valve) after 0.3 s. Its set-point runs away from it: once beyond the bound for the
  // configured time the station faults, stops the set-point, and stays faulted whatever comes.
  Fixture f;
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  const double bound = f.config.max_joint_divergence_rad;
  const std::int64_t fault_time_ns = f.config.divergence_fault_time.count();
  std::int64_t beyond_since_ns = -1;
  int i = 1;
  for (; i <= 2000 && f.controller.state() != SlaveState::kFaulted; ++i) {
    if (i == 30) f.arm_follows = false;  // from here the measured azimuth stays put
    if (!f.arm_follows) {
      const double azimuth = f.q_measured[0];
      f.q_measured = f.q_setpoint;
      f.q_measured[0] = azimuth;
    }
    f.command(shifted(start, {0.0, 0.0005 * i, 0.0}));
    if (beyond_since_ns < 0 && std::abs(f.q_measured[0] - f.q_setpoint[0]) > bound)
      beyond_since_ns = f.now_ns;
    f.cycle();
  }
  ASSERT_EQ(f.controller.state(), SlaveState::kFaulted) << "no fault after " << i << " cycles";
  EXPECT_EQ(f.controller.faultReason(), FaultReason::kJointDivergence);
  EXPECT_STREQ(toString(FaultReason::kJointDivergence), "joint_divergence");
  EXPECT_STREQ(toString(SlaveState::kFaulted), "fault");
  EXPECT_EQ(f.controller.faultJoint(), 0);
  EXPECT_GT(f.controller.faultDivergence(), bound);
  ASSERT_GT(beyond_since_ns, 0);
  // Not before the divergence lasted the configured time, and not much later (one cycle).
  EXPECT_GE(f.now_ns - beyond_since_ns, fault_time_ns - 10 * kMs);
  EXPECT_LE(f.now_ns - beyond_since_ns, fault_time_ns + 20 * kMs);
  // The set-point stops (at the acceleration limits) and stays; nothing but RESET leaves the fault.
  ASSERT_TRUE(f.cycleUntilAtRest());
  const kin::JointVector stopped = f.q_setpoint;
  ASSERT_TRUE(
      staysLatched(f, SlaveState::kFaulted, stopped, 100, 10, [&] { f.controller.onWriterChange(); }));
  EXPECT_EQ(f.controller.faults(), 1u);
  // RESET: idle, the set-point taken from the arm as it is (the stuck azimuth where it stuck).
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  EXPECT_EQ(f.controller.faultReason(), FaultReason::kNone);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, f.q_measured);
  for (int k = 0; k < 100; ++k) f.cycle();
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle) << "the re-seeded set-point agrees with the arm";
}

TEST(SlaveController, ABriefDivergenceDoesNotFault) {
  Fixture f;
  f.arm_follows = false;
  const double bound = f.config.max_joint_divergence_rad;
  const int cycles_within_time =
      static_cast<int>(config::toSeconds(f.config.divergence_fault_time) / kDt) - 2;
  for (int repeat = 0; repeat < 3; ++repeat) {
    f.q_measured[3] = titanQ0()[3] + 1.5 * bound;  // a knock: beyond the bound, but not for long
    for (int i = 0; i < cycles_within_time; ++i) f.cycle();
    f.q_measured = titanQ0();
    f.cycle();
  }
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  // Just inside the bound for a long time: no fault either.
  f.q_measured[3] = titanQ0()[3] + 0.99 * bound;
  for (int i = 0; i < 300; ++i) f.cycle();
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  EXPECT_EQ(f.controller.faults(), 0u);
  EXPECT_EQ(f.q_setpoint, titanQ0());
}

TEST(SlaveController, UnusableMeasurementFaults) {
  Fixture f;
  f.engageAtEe();
  f.arm_follows = false;
  f.q_measured[2] = std::numeric_limits<double>::quiet_NaN();
  f.cycle();
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted);
  EXPECT_EQ(f.controller.faultReason(), FaultReason::kMeasurementInvalid);
  EXPECT_TRUE(f.q_setpoint.allFinite());
  // RESET with the measurement still unusable keeps the set-point, and faults again.
  f.controller.reset(f.q_measured);
  f.cycle();
  EXPECT_TRUE(f.q_setpoint.allFinite());
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted);
}

TEST(SlaveController, DriverFaultLatchesAndResetStartsAtTheMeasuredArm) {
  Fixture f;
  f.engageAtEe();
  // Moving toward a target 2 cm away when the driver fails.
  const kin::Transform ahead = shifted(f.controller.setpointPose(), {0.02, 0, 0});
  for (int i = 0; i < 5; ++i) {
    f.command(ahead);
    f.cycle();
  }
  ASSERT_FALSE(f.controller.setpointVelocity().isZero()) << "not moving: vacuous";
  f.controller.driverFault();
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted);
  EXPECT_EQ(f.controller.faultReason(), FaultReason::kDriverFault);
  EXPECT_STREQ(toString(FaultReason::kDriverFault), "driver_fault");
  EXPECT_EQ(f.command(ahead), CommandOutcome::kIgnored);
  f.controller.engage(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted) << "an ENGAGE cleared the driver fault";
  // While the driver was off the arm was moved; RESET starts at once where it is (nothing was
  // written since the fault, so there is no moving set-point to brake first).
  f.arm_follows = false;
  f.q_measured[0] += 0.03;
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, f.q_measured);
  EXPECT_TRUE(f.controller.setpointVelocity().isZero());
}

// ---- the state machine and the resume checks ---------------------------------------------------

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
  f.controller.engage(f.q_measured);
  ASSERT_EQ(f.controller.state(), SlaveState::kArmed);
  const double jump = f.config.max_resume_jump_m;
  const kin::Transform ee = f.controller.setpointPose();
  // Far: refused, counted, and nothing moves.
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(1.1 * jump, 0, 0), Eigen::Vector3d(0, 0, -2 * jump),
                                        Eigen::Vector3d(0.3, 0.2, 0.1)}) {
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
    config::SlaveStationConfig c;
    c.max_tracking_error_m = 0.25;  // judge the speed bound alone
    Fixture f(c);
    f.engageAtEe();
    const kin::Transform start = f.controller.setpointPose();
    int followed = 0;
    for (int i = 1; i <= 100; ++i) {  // 1 s at 100 Hz
      f.cycle();
      if (f.command(shifted(start, {0.0, 0.0, speed * 0.01 * i})) != CommandOutcome::kFollowed) break;
      ++followed;
    }
    if (speed < c.max_ee_speed_m_s) {
      EXPECT_EQ(followed, 100) << speed << " m/s";
    } else {
      EXPECT_GE(followed, 14) << speed << " m/s";
      EXPECT_LE(followed, 19) << speed << " m/s";
      EXPECT_EQ(f.controller.holdReason(), HoldReason::kTooFast);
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
  EXPECT_EQ(
      f.command(rotated(f.controller.setpointPose(), {1.0, 0.0, 0.0}, 2.0 * f.config.max_resume_angle_rad)),
      CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(
      f.command(rotated(f.controller.setpointPose(), {1.0, 0.0, 0.0}, 0.5 * f.config.max_resume_angle_rad)),
      CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

TEST(SlaveController, TargetOutsideTheWorkspaceHolds) {
  config::SlaveStationConfig c;
  c.workspace_min_m = {0.2, -1.6, 0.3};  // a floor 7 cm below the start EE (z = 0.37 m)
  Fixture f(c);
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  CommandOutcome outcome = CommandOutcome::kFollowed;
  double z = start.translation().z();
  for (int i = 0; i < 300 && outcome == CommandOutcome::kFollowed; ++i) {  // down at 5 cm/s
    z -= 0.0005;
    outcome = f.command(shifted(start, {0.0, 0.0, z - start.translation().z()}));
    f.cycle();
  }
  EXPECT_EQ(outcome, CommandOutcome::kRefusedUnsafe);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kOutsideWorkspace);
  EXPECT_LT(z, 0.3);
  EXPECT_GT(z, 0.3 - 0.001);
  EXPECT_GE(f.controller.target().translation().z(), 0.3 - 1e-3);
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

TEST(SlaveController, TimeoutRunsOnTheInjectedMonotonicClock) {
  // The controller knows only the time it is given (the station gives it steady_clock): a wall
  // clock stepped back an hour cannot keep it "engaged" without commands.
  Fixture f;
  f.engageAtEe();
  const std::int64_t timeout_ns = f.config.command_timeout.count();
  f.now_ns += timeout_ns + kMs;
  f.controller.update(f.now_ns, f.q_measured, f.q_setpoint);
  EXPECT_EQ(f.controller.state(), SlaveState::kHolding);
  EXPECT_EQ(f.controller.holdReason(), HoldReason::kTimeout);
}

/// Drives the set-point along a line (y and z) at speed_m_s for `cycles`, so that it moves when
/// the test stops it.
void moveAlong(Fixture& f, int cycles, double speed_m_s = 0.05) {
  const kin::Transform start = f.controller.setpointPose();
  const Eigen::Vector3d step = Eigen::Vector3d(0.0, 1.0, 0.5).normalized() * speed_m_s * kDt;
  for (int i = 1; i <= cycles; ++i) {
    ASSERT_EQ(f.command(shifted(start, step * i)), CommandOutcome::kFollowed) << i;
    f.cycle();
  }
}

/// The set-point since history[from] (moving at v0): a stop along the line of motion. Every
/// joint slows in proportion (never speeds up nor reverses), within the acceleration limits, and
/// all are at rest together within the longest joint's v0 / a plus a cycle.
void expectStopsAlongItsLine(const Fixture& f, std::size_t from, const kin::JointVector& v0) {
  const kin::JointVector a = titanModel().accelerationMax();
  EXPECT_LE(worstAccelerationRatio(f.history, a, 0.1), 1.0 + 1e-9);
  double stop_s = 0.0;
  for (int j = 0; j < 6; ++j) stop_s = std::max(stop_s, std::abs(v0[j]) / a[j]);
  double previous_speed = std::numeric_limits<double>::infinity();
  for (std::size_t k = from + 1; k < f.history.size(); ++k) {
    const double dt = static_cast<double>(f.history[k].t_ns - f.history[k - 1].t_ns) * 1e-9;
    const kin::JointVector v = (f.history[k].q - f.history[k - 1].q) / dt;
    // v = c v0, 0 <= c <= the previous c: along the line, slowing.
    const double c = v.dot(v0) / v0.squaredNorm();
    EXPECT_LT((v - c * v0).norm(), 1e-9 * v0.norm()) << "left its line while stopping, step " << k;
    EXPECT_GE(c, 0.0) << "reversed while stopping, step " << k;
    EXPECT_LE(c, previous_speed + 1e-9) << "sped up while stopping, step " << k;
    previous_speed = c;
    if (c == 0.0) {
      const double took_s = static_cast<double>(f.history[k].t_ns - f.history[from].t_ns) * 1e-9;
      EXPECT_LE(took_s, stop_s + 2 * kDt);
      break;
    }
  }
}

TEST(SlaveController, EstopIsACategoryOneStopAtTheAccelerationLimits) {
  // While moving: the set-point decelerates at the limits to a stop (it does not jump, neither to
  // where it is nor to the lagging arm), then stays until reset.
  Fixture f;
  f.engageAtEe();
  moveAlong(f, 40, 0.2);
  ASSERT_GT(f.controller.setpointVelocity().cwiseAbs().maxCoeff(), 0.05);
  const kin::JointVector v0 = f.controller.setpointVelocity();
  const kin::JointVector q0 = f.q_setpoint;
  const std::size_t from = f.history.size() - 1;
  f.controller.estop();
  EXPECT_EQ(f.controller.state(), SlaveState::kEstopped);
  ASSERT_TRUE(f.cycleUntilAtRest(100));
  ASSERT_GT(f.history.size() - from, 3u) << "stopped at once: the test would not show the deceleration";
  expectStopsAlongItsLine(f, from, v0);
  // Within the stopping distance of the longest stop (v0 T / 2) plus a cycle of travel, per joint.
  const kin::JointVector a = titanModel().accelerationMax();
  double stop_s = 0.0;
  for (int j = 0; j < 6; ++j) stop_s = std::max(stop_s, std::abs(v0[j]) / a[j]);
  for (int j = 0; j < 6; ++j) {
    EXPECT_LE(std::abs(f.q_setpoint[j] - q0[j]), std::abs(v0[j]) * (0.5 * stop_s + kDt) + 1e-12) << j;
  }
  const kin::JointVector stopped = f.q_setpoint;
  staysLatched(f, SlaveState::kEstopped, stopped, 30, 5, [&] { f.controller.estop(); });
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  f.cycle();
  EXPECT_EQ(f.q_setpoint, stopped);
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kIgnored);
  // After reset it starts over: arm, then resume only at the EE where it stopped.
  f.controller.engage(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kArmed);
  EXPECT_EQ(f.command(shifted(f.controller.setpointPose(), {0.0, -0.1, 0.0})), CommandOutcome::kRefusedJump);
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
  // Reset outside an e-stop or fault changes nothing.
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
}

TEST(SlaveController, ResetWhileStoppingSeedsOnceAtRest) {
  Fixture f;
  f.engageAtEe();
  moveAlong(f, 40, 0.2);
  f.controller.estop();
  f.cycle();
  ASSERT_FALSE(f.controller.setpointVelocity().isZero(0.0));
  f.arm_follows = false;
  kin::JointVector moved = f.q_setpoint;
  moved[4] += 0.01;  // the arm is a little elsewhere
  f.q_measured = moved;
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  const kin::JointVector still_moving = f.q_setpoint;
  f.cycle();
  EXPECT_NE(f.q_setpoint, moved) << "taken from the arm before it stopped";
  EXPECT_NE(f.q_setpoint, still_moving);
  ASSERT_TRUE(f.cycleUntilAtRest(100));
  // Stopped smoothly first (the last sample is the seed itself), then taken from the arm.
  f.history.pop_back();
  EXPECT_LE(worstAccelerationRatio(f.history, titanModel().accelerationMax(), 0.1), 1.0 + 1e-9);
  EXPECT_EQ(f.q_setpoint, moved);
}

TEST(SlaveController, DisengageStopsAtTheAccelerationLimitsAndHolds) {
  Fixture f;
  f.engageAtEe();
  moveAlong(f, 30, 0.2);
  const std::size_t from = f.history.size() - 1;
  const kin::JointVector v0 = f.controller.setpointVelocity();
  f.controller.disengage();
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  ASSERT_TRUE(f.cycleUntilAtRest(100));
  expectStopsAlongItsLine(f, from, v0);
  const kin::JointVector held = f.q_setpoint;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kIgnored);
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
  // It reached the last target and came to rest without overshoot before the timeout.
  EXPECT_TRUE(f.controller.setpointVelocity().isZero(0.0));
  EXPECT_LT(positionError(f.controller.setpointPose(), shifted(start, {0.025, 0.0, 0.0})), 1e-4);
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

// ---- item 5: acceleration ---------------------------------------------------------------------

// The case: targets alternating +-1.25 mm every cycle (joint 4 reversed at 58 rad/s^2 at
// 100 Hz, 581 rad/s^2 at 1 kHz). Now every joint's acceleration stays within its limit over
// every window, at either rate, and the set-point hardly moves.
TEST(SlaveController, AlternatingTargetsStayWithinTheAccelerationLimitsAtEveryRate) {
  // At 1 kHz +-1.25 mm is 2.5 m/s, which the EE speed bound refuses; +-0.125 mm is its 0.25 m/s.
  for (const auto& [rate_hz, amplitude_m] : {std::pair{100.0, 0.00125}, std::pair{1000.0, 0.000125}}) {
    SCOPED_TRACE(std::to_string(rate_hz) + " Hz");
    config::SlaveStationConfig c;
    c.rate_hz = rate_hz;
    Fixture f(c);
    f.engageAtEe();
    const kin::Transform start = f.controller.setpointPose();
    const double dt = 1.0 / rate_hz;
    const int cycles = static_cast<int>(2.0 * rate_hz);  // 2 s
    double widest_m = 0.0;
    for (int i = 0; i < cycles; ++i) {
      const double side = i % 2 ? -1.0 : 1.0;
      ASSERT_EQ(f.command(shifted(start, {0.0, 0.0, amplitude_m * side})), CommandOutcome::kFollowed) << i;
      f.cycle(dt);
      widest_m = std::max(widest_m, positionError(f.controller.setpointPose(), start));
    }
    EXPECT_EQ(f.controller.state(), SlaveState::kEngaged);
    EXPECT_GT(f.controller.accelerationLimitedCycles(), static_cast<std::uint64_t>(cycles / 2));
    EXPECT_LE(worstAccelerationRatio(f.history, titanModel().accelerationMax(), 0.2), 1.0 + 1e-9);
    EXPECT_LE(worstVelocityRatio(f.history, titanModel().velocityMax(), 0.2), 1.0 + 1e-9);
    EXPECT_LT(widest_m, amplitude_m) << "the set-point swings less than the targets";
  }
}

// Whatever arrives, at random dt: every set-point is finite, inside the position limits, and
// within the velocity and acceleration limits over every window of real time; while not engaged
// it only slows down.
kin::JointVector singularConfiguration(std::mt19937& rng) {
  const kin::JointVector q_min = titanModel().positionMin();
  const kin::JointVector q_max = titanModel().positionMax();
  kin::JointVector q(6);
  for (int j = 0; j < 6; ++j) q[j] = std::uniform_real_distribution<double>(q_min[j], q_max[j])(rng);
  switch (rng() % 3) {
    case 0:
      q[4] = (rng() % 2 ? 1.0 : -1.0) * M_PI / 2;
      break;  // wrist axes aligned
    case 1:
      q[2] = -0.136;
      break;  // elbow singularity
    default:
      q.setZero();
      break;  // outstretched
  }
  return q;
}

using test::randomPose;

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
    case 1:
      return randomPose(rng, 2.5);  // anywhere around the arm, any orientation
    case 2:
      return eePose(singularConfiguration(rng));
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

TEST(SlaveController, PropertySetpointsStayFiniteInsideLimitsWithinVelocityAndAcceleration) {
  const kin::JointVector q_min = titanModel().positionMin();
  const kin::JointVector q_max = titanModel().positionMax();
  const kin::JointVector v_max = titanModel().velocityMax();
  const kin::JointVector a_max = titanModel().accelerationMax();
  long engaged_cycles = 0;
  long limited_cycles = 0;
  long accelerating_cycles = 0;
  long moved_cycles = 0;
  long stopping_cycles = 0;
  int holds = 0;
  double worst_acceleration = 0.0;
  double worst_velocity = 0.0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    config::SlaveStationConfig c;
    c.breach_fault_count = kMaxBreachFaultCount;  // keep it engaging: judge the motion limits
    c.breach_fault_window = std::chrono::milliseconds(100);
    Fixture f(c);
    f.engageAtEe();
    kin::JointVector previous = f.q_setpoint;
    kin::JointVector previous_v = kin::JointVector::Zero(6);
    int silent_cycles = 0;  // a stretch without commands (stream gap)
    for (int cycle = 0; cycle < 300; ++cycle) {
      const double roll = u01(rng);
      if (roll < 0.02)
        f.controller.estop();
      else if (roll < 0.05)
        f.controller.reset(f.q_measured);
      else if (roll < 0.10)
        f.controller.engage(f.q_measured);
      else if (roll < 0.11)
        f.controller.disengage();
      ASSERT_EQ(f.q_setpoint, previous) << "state changes must not move the set-point";
      if (silent_cycles > 0) {
        --silent_cycles;
      } else if (u01(rng) < 0.03) {
        silent_cycles = 5 + static_cast<int>(rng() % 40);  // 50-450 ms: often past the timeout
      } else {
        f.command(randomTarget(rng, f.controller), u01(rng) > 0.05);
      }
      const std::int64_t before_ns = f.now_ns;
      f.cycle(0.0002 + 0.0198 * u01(rng));  // 5 kHz to 50 Hz, at random
      const double dt = static_cast<double>(f.now_ns - before_ns) * 1e-9;
      const kin::JointVector& q = f.q_setpoint;
      ASSERT_EQ(q.size(), 6);
      ASSERT_TRUE(q.allFinite()) << "seed " << seed << " cycle " << cycle;
      const kin::JointVector v = (q - previous) / dt;
      for (int j = 0; j < 6; ++j) {
        ASSERT_GE(q[j], q_min[j]) << "seed " << seed << " cycle " << cycle << " joint " << j;
        ASSERT_LE(q[j], q_max[j]) << "seed " << seed << " cycle " << cycle << " joint " << j;
        ASSERT_LE(std::abs(q[j] - previous[j]), v_max[j] * dt * (1.0 + 1e-12))
            << "seed " << seed << " cycle " << cycle << " joint " << j;
      }
      if (f.controller.state() != SlaveState::kEngaged) {
        // Not following: only slowing down, never speeding up or turning back.
        for (int j = 0; j < 6; ++j) {
          ASSERT_LE(std::abs(v[j]), std::abs(previous_v[j]) + 1e-9)
              << "sped up while " << toString(f.controller.state());
          ASSERT_GE(v[j] * previous_v[j], -1e-18) << "reversed while " << toString(f.controller.state());
        }
        if (q != previous) ++stopping_cycles;
      } else {
        ++engaged_cycles;
      }
      if (q != previous) ++moved_cycles;
      if (f.controller.state() == SlaveState::kHolding) ++holds;
      // The reported set-point pose is the FK of the set-point handed out.
      ASSERT_LT((f.controller.setpointPose().matrix() - eePose(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
      previous = q;
      previous_v = v;
    }
    limited_cycles += static_cast<long>(f.controller.velocityLimitedCycles());
    accelerating_cycles += static_cast<long>(f.controller.accelerationLimitedCycles());
    worst_acceleration = std::max(worst_acceleration, worstAccelerationRatio(f.history, a_max, 0.2));
    worst_velocity = std::max(worst_velocity, worstVelocityRatio(f.history, v_max, 0.2));
  }
  EXPECT_LE(worst_acceleration, 1.0 + 1e-9);
  EXPECT_LE(worst_velocity, 1.0 + 1e-9);
  // The random sequences did exercise what they claim to.
  EXPECT_GT(worst_acceleration, 0.9);
  EXPECT_GT(engaged_cycles, 2000);
  EXPECT_GT(moved_cycles, 1500);
  EXPECT_GT(limited_cycles, 100);
  EXPECT_GT(accelerating_cycles, 500);
  EXPECT_GT(stopping_cycles, 50);
  EXPECT_GT(holds, 0);
}

TEST(SlaveController, StopsAtAStillTargetWithoutOvershootOrOscillation) {
  // A target 20 mm away (inside the burst allowance) reached at random cycle lengths: each joint
  // moves monotonically toward its final value, never past it, and comes exactly to rest.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    config::SlaveStationConfig c;
    c.ik.max_iterations = 10000;  // the IK converges in the first cycle: its goal stays still
    Fixture f(c);
    f.engageAtEe();
    const Eigen::Vector3d offset =
        Eigen::Vector3d(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5).normalized() * 0.02;
    const kin::Transform target = shifted(f.controller.setpointPose(), offset);
    ASSERT_EQ(f.command(target), CommandOutcome::kFollowed);
    std::vector<kin::JointVector> path{f.q_setpoint};
    for (int i = 0; i < 400; ++i) {
      f.command(target);
      f.cycle(0.0005 + 0.0195 * u01(rng));
      path.push_back(f.q_setpoint);
    }
    ASSERT_TRUE(f.controller.setpointVelocity().isZero(0.0)) << "seed " << seed;
    EXPECT_LT(positionError(f.controller.setpointPose(), target), 1e-4);
    const kin::JointVector final_q = path.back();
    for (int j = 0; j < 6; ++j) {
      const double direction = final_q[j] - path.front()[j];
      for (std::size_t k = 1; k < path.size(); ++k) {
        ASSERT_GE((path[k][j] - path[k - 1][j]) * direction, -1e-15)
            << "seed " << seed << " joint " << j << " turned back";
        ASSERT_LE(std::abs(final_q[j] - path[k][j]), std::abs(final_q[j] - path[k - 1][j]) + 1e-15);
      }
    }
    EXPECT_LE(worstAccelerationRatio(f.history, titanModel().accelerationMax(), 0.2), 1.0 + 1e-9);
  }
}

TEST(SlaveController, ChapterSixSpeedsBarelyNoticeTheAccelerationLimits) {
  // A 5 cm/s line, then a 90 degree turn at 4 cm/s (demo.yaml's box): the set-point EE stays
  // within 2 mm of the target (the stopping distance at these joint speeds is well under a mm),
  // and the acceleration limits cut only around the start and the corner.
  Fixture f;
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  double worst_m = 0.0;
  for (int i = 1; i <= 400; ++i) {
    const Eigen::Vector3d p =
        i <= 200 ? Eigen::Vector3d(0.0005 * i, 0.0, 0.0) : Eigen::Vector3d(0.1, 0.0, 0.0004 * (i - 200));
    ASSERT_EQ(f.command(shifted(start, p)), CommandOutcome::kFollowed) << i;
    f.cycle();
    worst_m = std::max(worst_m, positionError(f.controller.setpointPose(), f.controller.target()));
  }
  std::printf("note: set-point EE at most %.2f mm from the target; %llu acceleration-limited cycles of 400\n",
              worst_m * 1e3, static_cast<unsigned long long>(f.controller.accelerationLimitedCycles()));
  EXPECT_LT(worst_m, 0.002);
  EXPECT_LT(f.controller.accelerationLimitedCycles(), 40u);
}

// A flood: cycles 10 us apart (a command per cycle, as a station without a rate ceiling would
// run them). Each step is bounded by the real elapsed time, so over every window no joint moves
// faster or accelerates harder than its limits, however many cycles the window holds.
TEST(SlaveController, FloodOfCyclesNeverExceedsTheLimitsOverRealTime) {
  config::SlaveStationConfig c;
  c.max_tracking_error_m = 0.25;
  Fixture f(c);
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  constexpr double kStep = 10e-6;  // 10 us
  constexpr int kCycles = 50'000;  // 0.5 s
  f.history.reserve(kCycles + 10);
  const kin::Transform target = shifted(start, {0.0, 0.02, 0.0});
  for (int i = 0; i < kCycles; ++i) {
    f.command(target);
    f.cycle(kStep);
  }
  ASSERT_GT(f.controller.accelerationLimitedCycles(), 1000u);
  // Windows of 20 ms (2000 cycles) and more, from the recorded set-points.
  std::vector<Sample> thinned;
  for (std::size_t k = 0; k < f.history.size(); k += 100) thinned.push_back(f.history[k]);
  EXPECT_LE(worstVelocityRatio(thinned, titanModel().velocityMax(), 0.1), 1.0 + 1e-9);
  const double worst = worstAccelerationRatio(thinned, titanModel().accelerationMax(), 0.1);
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_GT(worst, 0.5);  // it did accelerate hard: the bound is what held it
}

// ---- item 6: the EE travel budget and repeated breaches ---------------------------------------

using FollowedTargets = std::vector<std::pair<std::int64_t, Eigen::Vector3d>>;

/// Engaged at the EE, 1000 cycles of 1 ms, each sending the target `next(i, setpoint EE pose,
/// last followed target)` along `direction`; returns the followed targets with their times.
template <class Next>
FollowedTargets runAttack(Fixture& f, Next next) {
  f.engageAtEe();
  FollowedTargets followed{{f.now_ns, f.controller.target().translation()}};
  Eigen::Vector3d last = f.controller.setpointPose().translation();
  for (int i = 0; i < 1000; ++i) {
    kin::Transform target = f.controller.setpointPose();
    target.translation() = next(i, target.translation(), last);
    if (f.command(target) == CommandOutcome::kFollowed) {
      last = target.translation();
      followed.emplace_back(f.now_ns, last);
    }
    f.cycle(0.001);
  }
  return followed;
}

const Eigen::Vector3d kAttackDirection = Eigen::Vector3d(0.0, 1.0, 0.3).normalized();

/// The bypass at 1 kHz for 1 s: resume (+4.5 mm from the set-point EE, within the 5 mm
/// resume distance), burst (+24.75 mm, within a full burst allowance), breach (+1 m: hold), again
/// and again.
FollowedTargets holdResumeAttack(Fixture& f) {
  return runAttack(f, [](int i, const Eigen::Vector3d& setpoint, const Eigen::Vector3d& last) -> Eigen::Vector3d {
    switch (i % 3) {
      case 0: return setpoint + 0.0045 * kAttackDirection;
      case 1: return last + 0.02475 * kAttackDirection;
      default: return last + 1.0 * kAttackDirection;
    }
  });
}

/// A harder variant: resume at the set-point EE + 4.5 mm, then run the target ahead at 0.5 m/s
/// (twice the bound) until refused, and again: the set-point gets moving, so only the budget
/// bounds how far the target gets. Before the fix each resume refilled a whole burst.
FollowedTargets resumeAndRunAttack(Fixture& f) {
  return runAttack(f, [&f](int, const Eigen::Vector3d& setpoint, const Eigen::Vector3d& last) -> Eigen::Vector3d {
    return f.controller.state() == SlaveState::kEngaged ? last + 0.0005 * kAttackDirection
                                                        : setpoint + 0.0045 * kAttackDirection;
  });
}

/// Over every pair of followed targets: their distance, and the path between them, minus what
/// the bound allows (speed x window + one burst); the largest excess [m] (<= 0: within).
double worstTravelExcess(const FollowedTargets& followed,
                         const config::SlaveStationConfig& c) {
  const double burst_m = c.max_ee_speed_m_s * config::toSeconds(c.ee_burst);
  double worst_excess_m = -burst_m;
  for (std::size_t k = 1; k < followed.size(); ++k) {
    double path_m = 0.0;
    for (std::size_t i = k; i-- > 0;) {
      path_m += (followed[i + 1].second - followed[i].second).norm();
      const double window_s = static_cast<double>(followed[k].first - followed[i].first) * 1e-9;
      const double allowed_m = c.max_ee_speed_m_s * window_s + burst_m;
      worst_excess_m = std::max(worst_excess_m, (followed[k].second - followed[i].second).norm() - allowed_m);
      worst_excess_m = std::max(worst_excess_m, path_m - allowed_m);
    }
  }
  return worst_excess_m;
}

TEST(SlaveController, HoldAndResumeDoNotRefillTheEeTravelBudget) {
  // The breach latch set as loose as it goes, to judge the budget alone: over every window the
  // followed target moves no farther than 0.25 m/s x window + one burst (25 mm); the issue
  // measured 0.43 m in 1 s.
  config::SlaveStationConfig c;
  c.breach_fault_count = kMaxBreachFaultCount;
  c.breach_fault_window = std::chrono::milliseconds(100);
  const double burst_m = c.max_ee_speed_m_s * config::toSeconds(c.ee_burst);
  {
    SCOPED_TRACE("resume +4.5 mm, burst +24.75 mm, breach +1 m");
    Fixture f(c);
    const auto followed = holdResumeAttack(f);
    ASSERT_NE(f.controller.state(), SlaveState::kFaulted);
    ASSERT_GT(followed.size(), 20u) << "the attack never got through: the test would be vacuous";
    EXPECT_LE(worstTravelExcess(followed, c), 1e-9);
    EXPECT_GT(f.controller.unsafeCommands(), 100u);
  }
  {
    SCOPED_TRACE("resume +4.5 mm, run at 0.5 m/s until refused");
    Fixture f(c);
    const auto followed = resumeAndRunAttack(f);
    ASSERT_NE(f.controller.state(), SlaveState::kFaulted);
    EXPECT_LE(worstTravelExcess(followed, c), 1e-9);
    const double travelled_m = (followed.back().second - followed.front().second).norm();
    std::printf("note: resume-and-run moved the target %.3f m in 1 s (bound %.3f m)\n", travelled_m,
                0.25 + burst_m);
    EXPECT_GT(travelled_m, 0.15) << "it did move: the budget is what held it";
    EXPECT_LE(travelled_m, 0.25 * 1.0 + burst_m + 1e-9);
    EXPECT_GT(f.controller.unsafeCommands(), 3u);
    // The arm's set-point did not outrun it either.
    EXPECT_LT(positionError(f.controller.setpointPose(),
                            kin::Transform(Eigen::Translation3d(followed.front().second))),
              0.25 * 1.0 + burst_m);
  }
}

TEST(SlaveController, RepeatedBreachesLatchAFaultThatOnlyResetClears) {
  Fixture f;  // the default latch: 3 breaches within 10 s
  const auto followed = holdResumeAttack(f);
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted);
  EXPECT_EQ(f.controller.faultReason(), FaultReason::kRepeatedBreaches);
  EXPECT_STREQ(toString(FaultReason::kRepeatedBreaches), "repeated_breaches");
  EXPECT_EQ(f.controller.unsafeCommands(), static_cast<std::uint64_t>(f.config.breach_fault_count));
  EXPECT_LE(followed.size(), 1u + 2u * static_cast<std::size_t>(f.config.breach_fault_count));
  // Latched: a well-behaved stream at the EE, ENGAGE, DISENGAGE change nothing; RESET does.
  f.controller.engage(f.q_measured);
  f.controller.disengage();
  ASSERT_TRUE(f.cycleUntilAtRest());
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kIgnored);
  EXPECT_EQ(f.controller.state(), SlaveState::kFaulted);
  f.controller.reset(f.q_measured);
  EXPECT_EQ(f.controller.state(), SlaveState::kIdle);
  f.controller.engage(f.q_measured);
  EXPECT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
}

TEST(SlaveController, BreachesFarApartOnlyHold) {
  // One honest breach now and then (a network stall's burst): the slave holds each time and the
  // mapper re-anchors; no fault.
  Fixture f;
  f.engageAtEe();
  const double window_s = config::toSeconds(f.config.breach_fault_window);
  const int cycles_apart = static_cast<int>(window_s / kDt) / (f.config.breach_fault_count - 1) + 10;
  for (int breach = 0; breach < 5; ++breach) {
    EXPECT_EQ(f.command(shifted(f.controller.setpointPose(), {0.0, 0.3, 0.0})),
              CommandOutcome::kRefusedUnsafe);
    EXPECT_EQ(f.controller.state(), SlaveState::kHolding) << breach;
    for (int i = 0; i < cycles_apart; ++i) f.cycle();
    ASSERT_EQ(f.command(f.controller.setpointPose()), CommandOutcome::kFollowed);
  }
  EXPECT_EQ(f.controller.faults(), 0u);
}

// ---- item 7: loose bounds are named at start-up ------------------------------------------------

TEST(SlaveBoundWarnings, NamesEveryBoundSetMuchLooserThanItsDefault) {
  const config::SlaveStationConfig defaults;
  EXPECT_TRUE(looseBoundWarnings(defaults).empty());
  config::SlaveStationConfig c;
  c.max_ee_speed_m_s = 1.0;
  c.max_resume_angle_rad = 0.5;
  c.workspace_min_m = {-5.0, -1.6, -0.8};
  c.workspace_max_m = {5.0, 1.6, 1.6};
  c.breach_fault_window = std::chrono::milliseconds(100);
  c.max_tracking_error_m = 0.09;  // 1.8x: not warned
  const std::vector<std::string> warnings = looseBoundWarnings(c);
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_NE(warnings[0].find("slave_station.max_ee_speed_m_s = 1 m/s is 4x looser than its default 0.25"),
            std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("max_resume_angle_rad"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[2].find("breach_fault_window_s"), std::string::npos) << warnings[2];
  EXPECT_NE(warnings[3].find("x width"), std::string::npos) << warnings[3];
}

// ---- the set-point limiter itself ---------------------------------------------------------------

TEST(SetpointLimiter, StoppingSpeedStopsWithinTheDistanceWhateverTheLaterSteps) {
  // From the stopping speed, braking at the limit over steps of random lengths covers at most the
  // distance, and the speed changes by at most a times the time between step middles.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double a = 2.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double distance = std::pow(10.0, -6.0 + 6.0 * u01(rng));
    const double dt = 1e-5 + 0.02 * u01(rng);
    double v = SetpointLimiter::stoppingSpeed(distance, a, dt);
    ASSERT_GE(v, 0.0);
    double travelled = v * dt;
    double previous_dt = dt;
    while (v > 0.0) {
      const double next_dt = u01(rng) < 0.5 ? 1e-5 + 0.02 * u01(rng) : 1e-6;
      v = std::max(0.0, v - a * 0.5 * (previous_dt + next_dt));
      travelled += v * next_dt;
      previous_dt = next_dt;
    }
    ASSERT_LE(travelled, distance * (1.0 + 1e-12)) << "distance " << distance << " dt " << dt;
  }
  // The fixed-step bound a(-dt/2 + sqrt(dt^2/4 + 2d/a)) is faster, and overshoots when the next
  // steps are shorter: this bound is what keeps a stop at random rates exact.
  EXPECT_LT(SetpointLimiter::stoppingSpeed(0.01, a, 0.01), a * (-0.005 + std::sqrt(0.000025 + 0.01)));
}

TEST(SetpointLimiter, BrakeStopsAlongItsLineAtTheLimit) {
  SetpointLimiter limiter(titanModel());
  limiter.restAt(titanQ0());
  kin::JointVector goal = titanQ0();
  goal.array() += 0.3;
  for (int i = 0; i < 50; ++i) limiter.track(goal, 0.01);
  const kin::JointVector v0 = limiter.velocity();
  ASSERT_GT(v0.cwiseAbs().minCoeff(), 0.05);
  const kin::JointVector a = titanModel().accelerationMax();
  // The joint that takes longest to stop decelerates at its limit; the others in proportion.
  int longest = 0;
  for (int j = 1; j < 6; ++j) {
    if (std::abs(v0[j]) / a[j] > std::abs(v0[longest]) / a[longest]) longest = j;
  }
  limiter.brake(0.01);
  EXPECT_NEAR(std::abs(v0[longest]) - std::abs(limiter.velocity()[longest]), a[longest] * 0.01, 1e-12);
  const double keep = limiter.velocity()[longest] / v0[longest];
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(limiter.velocity()[j], keep * v0[j], 1e-12) << j;
  int steps = 1;
  for (; steps < 100 && !limiter.atRest(); ++steps) limiter.brake(0.01);
  EXPECT_TRUE(limiter.atRest());
  EXPECT_LE(steps, static_cast<int>(std::ceil(std::abs(v0[longest]) / (a[longest] * 0.01))) + 1);
}

TEST(SetpointLimiter, StopsAtAFixedGoalWithoutOvershootAtRandomStepLengths) {
  // From rest toward goals near and far (some joints reach their velocity limits), with step
  // lengths from 10 us to 20 ms at random: each joint moves only toward its goal, never past it,
  // lands on it exactly and rests; the joints move along the straight line to the goal (the
  // limits scale the whole step); velocity and acceleration within the limits over every window.
  const kin::JointVector a = titanModel().accelerationMax();
  const kin::JointVector v_max = titanModel().velocityMax();
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    SetpointLimiter limiter(titanModel());
    const kin::JointVector q0 = titanQ0();
    limiter.restAt(q0);
    kin::JointVector goal = q0;
    const double reach = seed % 2 ? 1.0 : 0.01;
    for (int j = 0; j < 6; ++j) {
      goal[j] = std::clamp(q0[j] + reach * (2.0 * u01(rng) - 1.0), titanModel().positionMin()[j],
                           titanModel().positionMax()[j]);
    }
    const kin::JointVector line = goal - q0;
    std::vector<Sample> samples{{0, q0}};
    bool velocity_limited = false;
    for (int i = 0; i < 20000 && !(i > 0 && limiter.atRest()); ++i) {
      const std::int64_t dt_ns = std::llround((u01(rng) < 0.3 ? 1e-5 : 1e-5 + 0.02 * u01(rng)) * 1e9);
      const kin::JointVector before = limiter.position();
      limiter.track(goal, static_cast<double>(dt_ns) * 1e-9);
      const kin::JointVector& q = limiter.position();
      samples.push_back({samples.back().t_ns + dt_ns, q});
      for (int j = 0; j < 6; ++j) {
        ASSERT_GE((q[j] - before[j]) * line[j], 0.0) << "seed " << seed << " joint " << j << " turned back";
        ASSERT_LE(std::abs(goal[j] - q[j]), std::abs(goal[j] - before[j]))
            << "seed " << seed << " joint " << j;
        velocity_limited = velocity_limited || std::abs(limiter.velocity()[j]) > 0.999 * v_max[j];
      }
      const kin::JointVector along = q - q0;
      ASSERT_LT((along - along.dot(line) / line.squaredNorm() * line).norm(), 1e-9 * line.norm())
          << "seed " << seed;
    }
    ASSERT_TRUE(limiter.atRest()) << "seed " << seed;
    EXPECT_EQ(limiter.position(), goal) << "seed " << seed;
    if (reach > 0.5) {
      EXPECT_TRUE(velocity_limited) << "seed " << seed;
    }
    EXPECT_LE(worstAccelerationRatio(samples, a, 0.05), 1.0 + 1e-9) << "seed " << seed;
    EXPECT_LE(worstVelocityRatio(samples, v_max, 0.05), 1.0 + 1e-9) << "seed " << seed;
  }
}

TEST(SetpointLimiter, RefusesAModelWithoutAccelerationLimits) {
  std::vector<kin::JointLimits> limits = titanModel().limits();
  limits[3].acceleration_max = 0.0;
  const kin::ChainModel model("titan_without", titanModel().rows(), limits);
  EXPECT_FALSE(model.hasAccelerationLimits());
  EXPECT_THROW(SetpointLimiter{model}, std::invalid_argument);
  config::SlaveStationConfig c;
  EXPECT_THROW(SlaveController(model, c, titanQ0()), std::invalid_argument);
}

TEST(SlaveController, UpdateDoesNotAllocate) {
  Fixture f;
  SimSlaveDriver driver(titanModel(), titanQ0(), f.config.time_constant_s);
  kin::JointVector q(6), qdot(6);
  f.engageAtEe();
  const kin::Transform start = f.controller.setpointPose();
  f.history.reserve(f.history.size() + 500);
  test::AllocationScope scope;
  kin::Transform anchor = start;
  for (int i = 0; i < 400; ++i) {
    if (i < 100) f.command(shifted(anchor, {0.0, 0.0002 * i, 0.0}));  // then a gap: timeout, hold
    if (i == 150) anchor = f.controller.setpointPose();               // the mapper re-anchors
    if (i >= 150 && i < 160) f.command(shifted(anchor, {0.0, 0.0002 * (i - 150), 0.0}));
    if (i == 160) f.command(shifted(anchor, {0.0, 0.5, 0.0}));  // a breach: hold
    if (i == 200) f.controller.estop();
    if (i == 210) f.controller.reset(f.q_measured);
    if (i == 220) f.controller.engage(f.q_measured);
    if (i == 300) {
      f.arm_follows = false;
      f.q_measured[1] += 0.2;  // the arm elsewhere: divergence fault
    }
    f.cycle();
    driver.command(f.q_setpoint, kDt);
    driver.read(q, qdot);
  }
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_GE(f.controller.timeouts(), 1u);
  EXPECT_GE(f.controller.unsafeCommands(), 1u);
  EXPECT_EQ(f.controller.faults(), 1u);
}

}  // namespace
}  // namespace teleop::slave
