#pragma once
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::kin {

/// Pose of one D-H row, prev_T_this (eq 3.1).
Transform dhTransform(double a, double alpha, double d, double theta);

/// Fills data.base_T_frame for every frame (products of eq 3.1). q.size() == model.jointCount().
/// Real-time safe: no allocation.
void forwardKinematics(const ChainModel& model, const JointVector& q, ChainData& data);

/// Position in the base frame [m] of a point given in frame `frame` coordinates.
/// Precondition: forwardKinematics() has been computed.
Eigen::Vector3d pointInBase(const ChainData& data, int frame, const Eigen::Vector3d& point_in_frame);

}  // namespace teleop::kin
