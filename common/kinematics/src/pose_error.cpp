#include "teleop/kinematics/pose_error.hpp"

#include <cmath>

namespace teleop::kin {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation) {
  // R - R^T = 2 sin(theta) [axis]x and tr R = 1 + 2 cos(theta): one atan2, no quaternion. Below
  // theta ~ 0.9 pi this is as accurate as the symmetric-part route and a third of its cost (the
  // IK evaluates it every iteration); closer to pi sin(theta) carries too few digits of the axis,
  // and AngleAxis takes the axis from the symmetric part of R.
  constexpr double kNearPiCos = -0.95;
  const Eigen::Vector3d sin_axis(0.5 * (rotation(2, 1) - rotation(1, 2)), 0.5 * (rotation(0, 2) - rotation(2, 0)),
                                 0.5 * (rotation(1, 0) - rotation(0, 1)));
  const double cos_angle = 0.5 * (rotation.trace() - 1.0);
  if (cos_angle > kNearPiCos) {
    const double sin_angle = sin_axis.norm();
    // sin_angle = 0 only at theta = 0 (cos_angle > -0.95), where sin_axis is zero too.
    return sin_angle > 0.0 ? (std::atan2(sin_angle, cos_angle) / sin_angle) * sin_axis : sin_axis;
  }
  const Eigen::AngleAxisd angle_axis(rotation);
  return angle_axis.angle() * angle_axis.axis();
}

Twist poseError(const Transform& desired, const Transform& actual) {
  Twist error;
  error.head<3>() = desired.translation() - actual.translation();
  error.tail<3>() = rotationVector(desired.linear() * actual.linear().transpose());
  return error;
}

Twist twistBetween(const Transform& prev, const Transform& next, double dt) {
  return poseError(next, prev) / dt;  // eq 4.2
}

Transform applyDisplacement(const Transform& start, const Twist& delta) {
  Transform result = start;
  result.translation() += delta.head<3>();
  const double angle = delta.tail<3>().norm();
  if (angle > 0.0) {
    result.linear() = Eigen::AngleAxisd(angle, delta.tail<3>() / angle).toRotationMatrix() * start.linear();
  }
  return result;
}

}  // namespace teleop::kin
