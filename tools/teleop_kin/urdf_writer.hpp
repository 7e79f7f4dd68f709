#pragma once
#include <string>

#include "teleop/config/robot_config.hpp"

namespace teleop::kin_tool {

/// What a robot file does not say and a URDF needs.
struct UrdfOptions {
  /// ASSUMPTION: the robot files give no joint torques; URDF's <limit effort> is required, so
  /// every joint gets this value [N m] unless told otherwise (0: "not known", which ROS accepts).
  double effort_nm = 0.0;
  double visual_radius_m = 0.03;  ///< a sphere at every frame origin (rviz2 shows the chain)
};

/// A URDF of the robot file's standard D-H chain (eq 3.1, prev_T_this = Rz(theta) Tz(d) Tx(a)
/// Rx(alpha)): links "<robot>_base" and "<robot>_frame_<frame>" per D-H frame (' as p); per joint row a revolute joint named as in
/// the robot file (origin rpy = (0, 0, theta_offset), axis z, the file's position and velocity
/// limits) followed by a fixed joint Tz(d) Tx(a) Rx(alpha); per fixed row one fixed joint with the
/// row's whole transform; the last frame is the EE, also named "<robot>_ee".
std::string toUrdf(const config::RobotConfig& robot, const UrdfOptions& options = {});

}  // namespace teleop::kin_tool
