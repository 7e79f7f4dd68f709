#pragma once
// Fixed-capacity Eigen types shared by the kinematics, IK and mapping layers.
// Max-size dynamic matrices live on the stack: resizing them never touches the heap.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace teleop::kin {

/// Largest number of joints a chain may have (the benchmarks grow generic chains to 12).
constexpr int kMaxJoints = 12;
/// Largest number of D-H rows (joint rows plus fixed rows) in a chain.
constexpr int kMaxRows = 24;

/// Joint positions [rad] or velocities [rad/s], q1..qN.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
/// Geometric Jacobian 6xN, base frame, linear rows (vx, vy, vz) first, at the EE origin.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
/// Linear-velocity Jacobian 3xN of a point, base frame.
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;
/// Spatial velocity or small displacement, linear [m/s] first, then angular [rad/s].
using Twist = Eigen::Matrix<double, 6, 1>;
/// Rigid transform; `a_T_b` maps coordinates in frame b to frame a.
using Transform = Eigen::Isometry3d;

}  // namespace teleop::kin
