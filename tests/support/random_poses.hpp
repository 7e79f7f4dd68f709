#pragma once
// Random rotations and poses for the kinematics and mapping tests.
#include <Eigen/Geometry>
#include <random>

#include "teleop/kinematics/types.hpp"

namespace teleop::test {

/// A rotation uniform on SO(3): a normalised quaternion of four standard normal draws.
inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
      .normalized()
      .toRotationMatrix();
}

/// randomRotation at a translation uniform in [-reach, reach) on each axis (drawn after it).
inline kin::Transform randomPose(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  kin::Transform pose = kin::Transform::Identity();
  pose.linear() = randomRotation(rng);
  pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * reach;
  return pose;
}

}  // namespace teleop::test
