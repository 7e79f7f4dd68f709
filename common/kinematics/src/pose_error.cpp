#include "teleop/kinematics/pose_error.hpp"

#include <cmath>

namespace teleop::kin {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation) {
  // AngleAxis handles the angle near pi through the symmetric part of R; near 0 it returns a
  // zero angle with an arbitrary axis, which multiplies to zero.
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
