// The kinematic slave driver (driver: kinematic): joints at the set-point at once, velocity the
// set-point's change over dt; no lag, unlike the hydraulic sim driver. Like it, a start pose of
// its own and a jammed joint for the station's tests.
#include "kinematic_slave_driver.hpp"

#include <gtest/gtest.h>

#include "sim_slave_driver.hpp"
#include "test_robots.hpp"

namespace teleop::slave {
namespace {

TEST(KinematicSlaveDriver, IsAtTheSetPointAtOnce) {
  const kin::JointVector q0 = test::titan().initial_q;
  KinematicSlaveDriver driver(q0);
  kin::JointVector q(q0.size()), qdot(q0.size());
  driver.read(q, qdot);
  EXPECT_EQ(q, q0);
  EXPECT_TRUE(qdot.isZero());
  kin::JointVector target = q0;
  target.array() += 0.01;
  driver.command(target, 0.01);
  driver.read(q, qdot);
  EXPECT_EQ(q, target);
  EXPECT_TRUE(qdot.isApprox(kin::JointVector::Constant(q0.size(), 1.0)));
  // The hydraulic sim driver lags the same set-point (first order, tau = 30 ms).
  SimSlaveDriver lagging(test::titan().model, q0, 0.03);
  lagging.command(target, 0.01);
  lagging.read(q, qdot);
  EXPECT_GT((target - q).cwiseAbs().minCoeff(), 0.005);
}

TEST(KinematicSlaveDriver, StartsWhereItIsToldAndAJammedJointStays) {
  kin::JointVector start = test::titan().initial_q;
  start[0] = 0.4;
  SimArmSettings arm{start};
  arm.jam_joint = 0;
  arm.jam_after_s = 0.1;
  KinematicSlaveDriver driver(arm);
  kin::JointVector q(6), qdot(6);
  driver.read(q, qdot);
  EXPECT_EQ(q, start);
  kin::JointVector q_set = start;
  for (int k = 1; k <= 30; ++k) {
    q_set.array() += 0.001;
    driver.command(q_set, 0.01);
    driver.read(q, qdot);
    EXPECT_EQ(q[2], q_set[2]);
    if (k <= 10) {
      EXPECT_EQ(q[0], q_set[0]) << k;
    } else {
      EXPECT_EQ(q[0], start[0] + 0.010) << k;  // frozen where it was after 0.1 s of motion
      EXPECT_EQ(qdot[0], 0.0) << k;
    }
  }
}

}  // namespace
}  // namespace teleop::slave
