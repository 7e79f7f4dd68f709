#pragma once
#include "teleop/kinematics/types.hpp"

namespace teleop::kin {

/// Rotation vector (axis * angle [rad]) of a rotation matrix, robust near 0 and pi.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation);

/// 6-D error from `actual` to `desired`, both in the same frame: [p_d - p_a; rotvec(R_d R_a^T)],
/// the orientation part expressed in that frame. This is x_d - x of eq 4.15 with the orientation
/// difference taken on SO(3) instead of subtracting angles.
Twist poseError(const Transform& desired, const Transform& actual);

/// EE twist between consecutive samples (eq 4.2): poseError(next, prev) / dt.
Twist twistBetween(const Transform& prev, const Transform& next, double dt);

/// Pose reached from `start` by applying the small displacement `delta` (inverse of poseError).
Transform applyDisplacement(const Transform& start, const Twist& delta);

}  // namespace teleop::kin
