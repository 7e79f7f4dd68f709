// Pose error on SO(3) x R^3, its inverse applyDisplacement, and the twist of eq 4.2.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "random_poses.hpp"
#include "teleop/kinematics/pose_error.hpp"

namespace teleop::kin {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

/// A pose within 2 m of the origin on each axis.
Transform randomPose(std::mt19937& rng) { return test::randomPose(rng, 2.0); }

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

/// Rodrigues' formula, written out independently of Eigen's AngleAxis.
Eigen::Matrix3d rodrigues(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d k = rotation_vector / angle;
  Eigen::Matrix3d kx;
  kx << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * kx + (1.0 - std::cos(angle)) * kx * kx;
}

TEST(PoseError, ApplyingTheErrorReachesTheDesiredPose) {
  std::mt19937 rng(51);
  for (int trial = 0; trial < 2000; ++trial) {
    const Transform desired = randomPose(rng), actual = randomPose(rng);
    const Twist error = poseError(desired, actual);
    EXPECT_LE(error.tail<3>().norm(), kPi + 1e-12);
    EXPECT_LT(maxAbs(applyDisplacement(actual, error).matrix() - desired.matrix()), 1e-12);
  }
}

TEST(PoseError, OfADisplacementIsTheDisplacement) {
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> angle(0.0, kPi - 1e-6), u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Transform start = randomPose(rng);
    Twist delta;
    delta.head<3>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    delta.tail<3>() = angle(rng) * randomUnit(rng);
    const Transform moved = applyDisplacement(start, delta);
    EXPECT_LT((poseError(moved, start) - delta).cwiseAbs().maxCoeff(), 1e-9);
    // The rotation is applied on the left, about base-frame axes (Rodrigues, independently).
    EXPECT_LT(maxAbs(moved.linear() - rodrigues(delta.tail<3>()) * start.linear()), 1e-12);
  }
}

TEST(PoseError, IsAntisymmetricAndEquivariantUnderAChangeOfBase) {
  std::mt19937 rng(53);
  for (int trial = 0; trial < 1000; ++trial) {
    const Transform a = randomPose(rng), b = randomPose(rng), base = randomPose(rng);
    const Twist ab = poseError(a, b);
    if (ab.tail<3>().norm() > kPi - 1e-6) continue;  // the direction at exactly pi is a choice
    EXPECT_LT((poseError(b, a) + ab).cwiseAbs().maxCoeff(), 1e-10);
    // Expressing both poses in another base rotates both parts of the error.
    const Twist moved = poseError(base * a, base * b);
    EXPECT_LT((moved.head<3>() - base.linear() * ab.head<3>()).norm(), 1e-10);
    EXPECT_LT((moved.tail<3>() - base.linear() * ab.tail<3>()).norm(), 1e-10);
  }
}

TEST(RotationVector, InvertsRodriguesOverTheWholeRange) {
  std::mt19937 rng(54);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d phi = angle(rng) * randomUnit(rng);
    EXPECT_LT((rotationVector(rodrigues(phi)) - phi).norm(), 1e-9);
  }
}

TEST(RotationVector, NearPi) {
  std::mt19937 rng(55);
  for (double offset : {1e-3, 1e-6, 1e-9, 1e-12, 0.0}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d axis = randomUnit(rng);
      const Eigen::Matrix3d r = rodrigues((kPi - offset) * axis);
      const Eigen::Vector3d phi = rotationVector(r);
      ASSERT_TRUE(phi.allFinite());
      EXPECT_NEAR(phi.norm(), kPi - offset, 1e-7) << offset;
      // At pi, +axis and -axis are the same rotation: the axis is only defined up to sign.
      EXPECT_NEAR(std::abs(phi.normalized().dot(axis)), 1.0, 1e-7) << offset;
      EXPECT_LT(maxAbs(rodrigues(phi) - r), 1e-9) << offset;
    }
  }
  // Slightly past pi the shortest rotation is the other way round, just below pi.
  const Eigen::Vector3d axis = randomUnit(rng);
  const Eigen::Vector3d phi = rotationVector(rodrigues((kPi + 1e-3) * axis));
  EXPECT_NEAR(phi.norm(), kPi - 1e-3, 1e-9);
  EXPECT_NEAR(phi.normalized().dot(axis), -1.0, 1e-9);
}

TEST(RotationVector, NearZero) {
  std::mt19937 rng(56);
  EXPECT_TRUE(rotationVector(Eigen::Matrix3d::Identity()).isZero(0.0));
  for (double angle : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d phi = angle * randomUnit(rng);
      const Eigen::Vector3d recovered = rotationVector(rodrigues(phi));
      ASSERT_TRUE(recovered.allFinite());
      // Absolute accuracy near zero is set by the rounding of the matrix entries.
      EXPECT_LT((recovered - phi).norm(), 1e-15 + 1e-9 * angle) << angle;
    }
  }
}

TEST(TwistBetween, RecoversAConstantTwist) {
  // A body moving with constant twist [v; w] in the base frame: p(t) = p0 + v t,
  // R(t) = exp(w t) R0. eq 4.2 over any interval with |w| dt < pi returns [v; w].
  std::mt19937 rng(57);
  std::uniform_real_distribution<double> u(-1.0, 1.0), interval(1e-4, 0.5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Transform start = randomPose(rng);
    Twist twist;
    twist.head<3>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    twist.tail<3>() = 3.0 * u(rng) * randomUnit(rng);
    const double t0 = interval(rng), dt = interval(rng);
    const auto pose = [&](double t) {
      Transform p = start;
      p.translation() += twist.head<3>() * t;
      p.linear() = rodrigues(twist.tail<3>() * t) * start.linear();
      return p;
    };
    const Twist measured = twistBetween(pose(t0), pose(t0 + dt), dt);
    EXPECT_LT((measured - twist).cwiseAbs().maxCoeff(), 1e-9 / dt) << dt;
    EXPECT_LT((measured - poseError(pose(t0 + dt), pose(t0)) / dt).cwiseAbs().maxCoeff(), 1e-15 / dt);
  }
}

TEST(ApplyDisplacement, ZeroDisplacementIsIdentityMap) {
  std::mt19937 rng(58);
  for (int trial = 0; trial < 100; ++trial) {
    const Transform start = randomPose(rng);
    EXPECT_TRUE(applyDisplacement(start, Twist::Zero()).isApprox(start, 0.0));
    EXPECT_LT(poseError(start, start).cwiseAbs().maxCoeff(), 1e-15);  // R R^T is I up to rounding
  }
}

}  // namespace
}  // namespace teleop::kin
