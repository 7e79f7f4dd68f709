#pragma once
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::kin {

/// Geometric Jacobian 6xN at the EE origin, in the base frame, linear rows first:
/// column j = [z_j x (p_ee - p_j); z_j] for revolute joint j (eq 4.1: x_dot = J q_dot).
/// Precondition: forwardKinematics() has been computed. Real-time safe.
void jacobianBase(const ChainModel& model, const ChainData& data, Jacobian& jacobian_base);

/// Linear-velocity Jacobian 3xN of a point rigidly attached to frame `frame`, given by its
/// base-frame position `point_base`. Joints whose row lies after `frame` get zero columns
/// (they do not move the point). Precondition: forwardKinematics(). Real-time safe.
void pointJacobianBase(const ChainModel& model, const ChainData& data, int frame,
                       const Eigen::Vector3d& point_base, PointJacobian& jacobian_base);

}  // namespace teleop::kin
