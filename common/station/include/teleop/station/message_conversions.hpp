#pragma once
// Conversions between the DDS messages and the kinematics types. The *FromMessage functions
// validate what arrives from the network; none of them allocates once the message's vectors
// have reached their size (the streams reuse one message object per writer).
#include "teleop/kinematics/types.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/Geometry.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/Wrench.h"

namespace teleop::station {

/// Pose message from a transform (orientation as a unit quaternion).
void toMessage(const kin::Transform& pose, msg::Pose& out);

/// Transform from a pose message. False (out untouched) when a value is not finite or the
/// quaternion's norm is off by more than 1e-6 (a corrupted or foreign sample).
bool fromMessage(const msg::Pose& in, kin::Transform& out);

/// A vector message from a vector.
void toMessage(const Eigen::Vector3d& v, msg::Vector3& out);

/// The force and torque of a wrench message: false when a value is not finite (outputs untouched).
bool wrenchFromMessage(const msg::Wrench& in, Eigen::Vector3d& force, Eigen::Vector3d& torque);

/// Copies q (and qdot, when given with the same size) into the message's sequences.
void toMessage(const kin::JointVector& q, const kin::JointVector* qdot, msg::JointState& out);

/// Joint positions from a message: false when the count differs from `joint_count` or any value
/// is not finite (out untouched).
bool jointsFromMessage(const msg::JointState& in, int joint_count, kin::JointVector& out);

/// Target pose and twist of a Cartesian command: false when anything is not finite or the pose
/// is invalid (outputs untouched).
bool commandFromMessage(const msg::CartesianCommand& in, kin::Transform& base_T_target, kin::Twist& twist);

}  // namespace teleop::station
