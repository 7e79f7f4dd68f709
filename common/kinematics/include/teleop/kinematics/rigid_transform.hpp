#pragma once
#include <Eigen/Core>

#include "teleop/kinematics/types.hpp"

namespace teleop::kin {

/// Largest |R^T R - I| entry accepted for a rotation block, everywhere a pose or rotation enters
/// the system (IK targets, the mapper's input poses, the index rotation of a deployment).
/// ASSUMPTION: FK products stay within 1e-12 of orthonormal and a matrix typed with 7 significant
/// digits within 1e-7; 1e-6 still catches corrupted samples.
inline constexpr double kRotationTolerance = 1e-6;

/// max |R^T R - I| entry. Real-time safe.
double orthonormalityError(const Eigen::Matrix3d& r);

/// True when `r` is finite, orthonormal within kRotationTolerance and proper (det > 0).
/// Real-time safe.
bool isRotation(const Eigen::Matrix3d& r);

/// True when `t` is finite and its rotation block isRotation(). Real-time safe.
bool isRigidTransform(const Transform& t);

}  // namespace teleop::kin
