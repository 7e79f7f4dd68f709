// The simulated hydraulic arm (SimSlaveDriver, driver: sim): the first-order lag, the rate limit
// without overshoot, and, for the station's tests, a start pose other than the robot file's and
// a joint that jams (a stuck valve) a set time after the arm first moves.
#include "sim_slave_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_robots.hpp"

namespace teleop::slave {
namespace {

constexpr double kDt = 0.01;

const kin::ChainModel& titanModel() { return test::titan().model; }
const kin::JointVector& titanQ0() { return test::titan().initial_q; }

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
    const kin::JointVector q_set =
        (kin::JointVector(6) << 1.0, 1.2, -1.5, -1.0, 1.0, -2.5).finished();  // far from q0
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
  const kin::JointVector q_set =
      q0 + 0.001 * kin::JointVector::Unit(6, 0);  // below 40 deg/s * 10 ms = 7 mrad
  SimSlaveDriver driver(titanModel(), q0, 0.0);
  kin::JointVector q(6), qdot(6);
  driver.command(q_set, kDt);
  driver.read(q, qdot);
  EXPECT_EQ(q, q_set);
  EXPECT_NEAR(qdot[0], 0.1, 1e-12);
}

TEST(SimSlaveDriver, StartsWhereItIsToldAndStaysThereWithoutCommand) {
  kin::JointVector start = titanQ0();
  start << 0.3, 0.6, -1.4, 0.7, -0.2, 0.4;
  SimSlaveDriver driver(titanModel(), SimArmSettings{start}, 0.03);
  kin::JointVector q(6), qdot(6);
  driver.read(q, qdot);
  EXPECT_EQ(q, start);
  for (int k = 0; k < 100; ++k) {
    driver.command(start, kDt);  // the station holds it where it is
    driver.read(q, qdot);
    ASSERT_EQ(q, start);
  }
}

TEST(SimSlaveDriver, AJammedJointFreezesAfterTheArmHasMovedForTheSetTime) {
  // Joint 2 (0-based 1) jams 0.5 s after the arm's first motion: before that it follows; from then
  // on it stays where it was, velocity 0, while the other joints keep following.
  SimArmSettings arm{titanQ0()};
  arm.jam_joint = 1;
  arm.jam_after_s = 0.5;
  SimSlaveDriver driver(titanModel(), arm, 0.03);
  kin::JointVector q(6), qdot(6);
  // Idle for a second: the clock of the jam does not run.
  for (int k = 0; k < 100; ++k) driver.command(titanQ0(), kDt);
  kin::JointVector q_set = titanQ0();
  double frozen_at = 0.0;
  for (int k = 1; k <= 150; ++k) {
    q_set.array() += 0.001;  // 0.1 rad/s on every joint
    driver.command(q_set, kDt);
    driver.read(q, qdot);
    if (k < 50) {
      if (k > 5) {
        EXPECT_GT(qdot[1], 0.05) << k;  // past the lag's rise
      }
      frozen_at = q[1];
    } else {
      EXPECT_EQ(qdot[1], 0.0) << k;
      EXPECT_EQ(q[1], frozen_at) << k;
    }
    if (k > 5) {
      EXPECT_GT(qdot[0], 0.05) << k;
    }
  }
  EXPECT_GT(q_set[1] - q[1], 0.09);  // its set-point ran away from it
}

}  // namespace
}  // namespace teleop::slave
