#pragma once
#include <Eigen/Core>

#include "teleop/kinematics/types.hpp"

namespace teleop::bilateral {

/// Force [N] and torque [N m] at an arm's EE, in its base frame.
struct EeWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// The EE wrench w = [f; m] that explains the measured joint efforts tau = J^T w (the static
/// relation of a wrench at the EE and the joint torques it causes), by damped least squares:
/// (J J^T + lambda^2 I) w = J tau, so that near a singularity (where a wrench direction causes no
/// torque and cannot be seen) the estimate stays bounded instead of blowing up. `jacobian_base` is
/// the geometric Jacobian at the measured joints (kin::jacobianBase), linear rows first. A
/// non-finite input gives a zero wrench (returns false). Real-time safe.
bool wrenchFromJointEfforts(const kin::Jacobian& jacobian_base, const kin::JointVector& tau, EeWrench& wrench,
                            double lambda = 1e-3);

/// The joint torques that display the EE force f_base [N] (no torque): tau = J_v^T f, J_v the
/// linear rows of the Jacobian. Real-time safe.
void jointEffortsForForce(const kin::Jacobian& jacobian_base, const Eigen::Vector3d& f_base,
                          kin::JointVector& tau);

}  // namespace teleop::bilateral
