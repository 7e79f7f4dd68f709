// The kinematic slave driver (driver: kinematic): joints at the set-point at once, velocity the
// set-point's change over dt; no lag, unlike the hydraulic sim driver.
#include <gtest/gtest.h>

#include "kinematic_slave_driver.hpp"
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

}  // namespace
}  // namespace teleop::slave
