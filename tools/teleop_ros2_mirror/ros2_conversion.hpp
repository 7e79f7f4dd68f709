#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "ros2_msgs/Ros2StandardMessages.h"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "urdf_tree.hpp"

// The project's samples as ROS 2 standard messages (docs/ros2.md): no I/O, no DDS.
namespace teleop::ros2_mirror {

namespace ros_msg {
using Time = builtin_interfaces::msg::dds_::Time_;
using JointState = sensor_msgs::msg::dds_::JointState_;
using PoseStamped = geometry_msgs::msg::dds_::PoseStamped_;
using TwistStamped = geometry_msgs::msg::dds_::TwistStamped_;
using WrenchStamped = geometry_msgs::msg::dds_::WrenchStamped_;
using TransformStamped = geometry_msgs::msg::dds_::TransformStamped_;
using TFMessage = tf2_msgs::msg::dds_::TFMessage_;
using String = std_msgs::msg::dds_::String_;
using DiagnosticArray = diagnostic_msgs::msg::dds_::DiagnosticArray_;
using DiagnosticStatus = diagnostic_msgs::msg::dds_::DiagnosticStatus_;
}  // namespace ros_msg

/// builtin_interfaces/Time of a wall-clock time [ns since 1970]: sec = floor(t / 1e9), nanosec
/// in [0, 1e9) (so -1 ns is sec -1, nanosec 999999999).
ros_msg::Time rosTime(std::int64_t unix_ns);

/// The time a joint sample stands for, as the recorder's t_ns: a master sample's source time, a
/// slave sample's publish time (when it was measured).
std::int64_t sampleTimeNs(const msg::JointState& sample, bool slave);

/// A JointState with the robot file's joint names; velocity as the sample has it when it has one
/// per joint, else empty; effort empty (the system carries none). frame_id empty, as ROS 2 publishers do.
void toJointState(const msg::JointState& in, std::int64_t stamp_ns, const std::vector<std::string>& names,
                  ros_msg::JointState& out);

/// A pose in `frame`; the quaternion in ROS order (x, y, z, w).
void toPoseStamped(const Eigen::Isometry3d& frame_T_pose, std::int64_t stamp_ns, const std::string& frame,
                   ros_msg::PoseStamped& out);

/// The command's target pose (slave base frame `frame`), stamped with its publish time.
void toTargetPose(const msg::CartesianCommand& in, const std::string& frame, ros_msg::PoseStamped& out);
/// The command's twist: linear = twist[0..2], angular = twist[3..5].
void toTargetTwist(const msg::CartesianCommand& in, const std::string& frame, ros_msg::TwistStamped& out);

/// A force feedback wrench (the slave's, or the force for the master) in `frame`, stamped with
/// its measurement time (the recorder's measured_t_ns).
void toWrenchStamped(const msg::Wrench& in, const std::string& frame, ros_msg::WrenchStamped& out);

/// One DiagnosticStatus of a station's Status, as teleop-mcap writes status.csv rows: name
/// "teleop/<station>", level OK (idle, engaged, starting), WARN (holding), ERROR (estopped,
/// fault), message "<state>" or "<state>: <message>", the counters as key-values.
void toDiagnosticStatus(const msg::StationStatus& in, ros_msg::DiagnosticStatus& out);

/// A TransformStamped parent -> child.
ros_msg::TransformStamped toTransform(const Eigen::Isometry3d& parent_T_child, std::int64_t stamp_ns,
                                      const std::string& parent, const std::string& child);

/// The fixed joints of `tree` (what robot_state_publisher sends on /tf_static), appended.
void appendStaticTransforms(const urdf::UrdfTree& tree, std::int64_t stamp_ns, ros_msg::TFMessage& out);
/// The revolute joints of `tree` at joint positions `q` (what it sends on /tf); `out` is
/// overwritten. False, `out` untouched, when q has not one value per joint.
bool toMovingTransforms(const urdf::UrdfTree& tree, const std::vector<double>& q, std::int64_t stamp_ns,
                        ros_msg::TFMessage& out);

}  // namespace teleop::ros2_mirror
