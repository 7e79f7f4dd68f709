#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "teleop/config/robot_config.hpp"

namespace teleop::urdf {

/// One URDF joint of a robot file's D-H chain: what the URDF writes and what the TF tree of the
/// ROS 2 mirror publishes, from one description, so the two cannot disagree.
struct UrdfJoint {
  std::string name;
  std::string parent;  ///< link names
  std::string child;
  bool revolute = false;
  int joint_index = -1;  ///< revolute: the robot file's joint (its q index)
  /// Fixed: parent_T_child. Revolute: the origin, Rz(theta_offset); the joint turns about z after it.
  double xyz[3] = {0, 0, 0};
  double rpy[3] = {0, 0, 0};  ///< URDF order: R = Rz(yaw) Ry(pitch) Rx(roll)
  double position_min = 0, position_max = 0, velocity_max = 0;  ///< revolute only
};

/// A robot file's standard D-H chain (eq 3.1, prev_T_this = Rz(theta) Tz(d) Tx(a) Rx(alpha)) as
/// URDF links and joints: links "<robot>_base" and "<robot>_frame_<frame>" per D-H frame (' as
/// p); per joint row a revolute joint named as in the robot file (origin Rz(theta_offset), axis
/// z) into a "<frame>_turned" link, then a fixed joint Tz(d) Tx(a) Rx(alpha); per fixed row one
/// fixed joint with the row's whole transform; the last frame is the EE, also "<robot>_ee".
struct UrdfLink {
  std::string name;
  bool at_dh_frame = false;  ///< a D-H frame (or the base): the URDF draws a marker there
};

struct UrdfTree {
  std::string robot_name;
  std::string base_link;          ///< "<robot>_base"
  std::string ee_link;            ///< "<robot>_ee"
  std::vector<UrdfLink> links;    ///< in chain order
  std::vector<UrdfJoint> joints;  ///< in chain order
};

UrdfTree describeUrdf(const config::RobotConfig& robot);

/// parent_T_child of a joint at the joint position q_j (ignored for a fixed joint).
Eigen::Isometry3d parentTChild(const UrdfJoint& joint, double q_j);

}  // namespace teleop::urdf
