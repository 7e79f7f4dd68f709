// Geometric and point Jacobians against central finite differences of forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "random_joints.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "test_robots.hpp"

namespace teleop::kin {
namespace {

constexpr int kConfigurations = 500;
constexpr double kStep = 1e-6;       // [rad] finite-difference step
constexpr double kTolerance = 1e-6;  // central differences are O(h^2) plus rounding O(eps / h)

std::vector<const config::RobotConfig*> robots() { return {&test::titan(), &test::wam()}; }

using test::randomJoints;

Transform eePose(const ChainModel& model, const JointVector& q) {
  ChainData data(model);
  forwardKinematics(model, q, data);
  return data.base_T_ee();
}

/// One robot at a random configuration q, with its forward kinematics and base Jacobian there.
struct RandomConfiguration {
  const ChainModel& model;
  JointVector q;
  ChainData data;
  Jacobian jacobian;
};

/// Calls check(at, rng) at `trials` random configurations of each robot, drawn by a generator seeded
/// with `seed` per robot; a fatal failure ends the run as it would the test.
template <class Check>
void atRandomConfigurations(std::mt19937::result_type seed, int trials, Check check) {
  for (const config::RobotConfig* robot : robots()) {
    RandomConfiguration at{robot->model, {}, ChainData(robot->model), {}};
    std::mt19937 rng(seed);
    for (int trial = 0; trial < trials; ++trial) {
      at.q = randomJoints(rng, at.model.jointCount());
      forwardKinematics(at.model, at.q, at.data);
      jacobianBase(at.model, at.data, at.jacobian);
      check(at, rng);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(Jacobian, ColumnsMatchCentralDifferencesOfForwardKinematics) {
  atRandomConfigurations(41, kConfigurations, [](const RandomConfiguration& at, std::mt19937&) {
    const ChainModel& model = at.model;
    const int n = model.jointCount();
    ASSERT_EQ(at.jacobian.cols(), n);
    for (int j = 0; j < n; ++j) {
      JointVector q_plus = at.q, q_minus = at.q;
      q_plus[j] += kStep;
      q_minus[j] -= kStep;
      // Linear and angular parts both from the pose error of the perturbed poses, rotation on SO(3).
      const Twist column = poseError(eePose(model, q_plus), eePose(model, q_minus)) / (2.0 * kStep);
      EXPECT_LT((at.jacobian.col(j) - column).cwiseAbs().maxCoeff(), kTolerance)
          << model.name() << " joint " << j + 1 << " q = " << at.q.transpose();
    }
  });
}

TEST(Jacobian, TimesJointVelocityIsTheEndEffectorTwist) {
  std::uniform_real_distribution<double> rate(-1.5, 1.5);
  constexpr double dt = 1e-6;  // [s]
  atRandomConfigurations(42, kConfigurations, [&](const RandomConfiguration& at, std::mt19937& rng) {
    const ChainModel& model = at.model;
    const int n = model.jointCount();
    JointVector qdot(n);
    for (int j = 0; j < n; ++j) qdot[j] = rate(rng);
    // eq 4.1 vs eq 4.2: the twist over a short interval centred on q.
    const JointVector q_before = at.q - 0.5 * dt * qdot, q_after = at.q + 0.5 * dt * qdot;
    const Twist twist = twistBetween(eePose(model, q_before), eePose(model, q_after), dt);
    const Twist predicted = at.jacobian * qdot;
    EXPECT_LT((predicted - twist).cwiseAbs().maxCoeff(), kTolerance) << model.name();
  });
}

TEST(Jacobian, AngularRowsAreJointAxesAndLinearRowsAreOrthogonalToThem) {
  atRandomConfigurations(43, 100, [](const RandomConfiguration& at, std::mt19937&) {
    for (int j = 0; j < at.model.jointCount(); ++j) {
      const Eigen::Vector3d linear = at.jacobian.col(j).head<3>(), angular = at.jacobian.col(j).tail<3>();
      EXPECT_NEAR(angular.norm(), 1.0, 1e-14);
      EXPECT_NEAR(linear.dot(angular), 0.0, 1e-14);
    }
  });
}

TEST(PointJacobian, MatchesCentralDifferencesOnEveryFrame) {
  for (const config::RobotConfig* robot : robots()) {
    const ChainModel& model = robot->model;
    const int n = model.jointCount();
    ChainData data(model), data_plus(model), data_minus(model);
    PointJacobian jacobian;
    std::mt19937 rng(44);
    std::uniform_real_distribution<double> coordinate(-0.5, 0.5);
    for (int trial = 0; trial < 100; ++trial) {
      const JointVector q = randomJoints(rng, n);
      forwardKinematics(model, q, data);
      for (int frame = 0; frame < model.frameCount(); ++frame) {
        const Eigen::Vector3d point_in_frame(coordinate(rng), coordinate(rng), coordinate(rng));
        pointJacobianBase(model, data, frame, pointInBase(data, frame, point_in_frame), jacobian);
        ASSERT_EQ(jacobian.cols(), n);
        for (int j = 0; j < n; ++j) {
          JointVector q_plus = q, q_minus = q;
          q_plus[j] += kStep;
          q_minus[j] -= kStep;
          forwardKinematics(model, q_plus, data_plus);
          forwardKinematics(model, q_minus, data_minus);
          const Eigen::Vector3d column =
              (pointInBase(data_plus, frame, point_in_frame) - pointInBase(data_minus, frame, point_in_frame)) /
              (2.0 * kStep);
          EXPECT_LT((jacobian.col(j) - column).cwiseAbs().maxCoeff(), kTolerance)
              << model.name() << " frame " << frame << " joint " << j + 1;
          // A joint whose row comes after the frame does not move the point: exactly zero.
          if (model.axisFrameOfJoint(j) >= frame) {
            EXPECT_TRUE(jacobian.col(j).isZero(0.0)) << model.name() << " frame " << frame << " joint " << j + 1;
            EXPECT_LT(column.norm(), 1e-12);
          }
        }
      }
    }
  }
}

TEST(PointJacobian, AtTheEndEffectorOriginIsTheLinearJacobian) {
  PointJacobian point_jacobian;
  atRandomConfigurations(45, 100, [&](const RandomConfiguration& at, std::mt19937&) {
    pointJacobianBase(at.model, at.data, at.model.eeFrame(), at.data.base_T_ee().translation(),
                      point_jacobian);
    EXPECT_LT((point_jacobian - at.jacobian.topRows<3>()).cwiseAbs().maxCoeff(), 1e-15);
  });
}

TEST(Jacobian, DoesNotAllocate) {
  test::BothRobotsAtRandomJoints arms(46);
  Jacobian jacobian;
  PointJacobian point_jacobian;
  double sink = 0.0;
  test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    forwardKinematics(arms.titan, arms.q_titan, arms.titan_data);
    jacobianBase(arms.titan, arms.titan_data, jacobian);
    sink += jacobian(0, 0);
    forwardKinematics(arms.wam, arms.q_wam, arms.wam_data);
    jacobianBase(arms.wam, arms.wam_data, jacobian);
    pointJacobianBase(arms.wam, arms.wam_data, 4, pointInBase(arms.wam_data, 4, Eigen::Vector3d(0.1, 0.0, 0.0)),
                      point_jacobian);
    sink += jacobian(1, 1) + point_jacobian(2, 0);
  }
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace teleop::kin
