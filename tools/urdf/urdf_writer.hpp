#pragma once
#include <string>

#include "teleop/config/robot_config.hpp"

namespace teleop::urdf {

/// What a robot file does not say and a URDF needs.
struct UrdfOptions {
  /// ASSUMPTION: the robot files give no joint torques; URDF's <limit effort> is required, so
  /// every joint gets this value [N m] unless told otherwise (0: "not known", which ROS accepts).
  double effort_nm = 0.0;
  double visual_radius_m = 0.03;  ///< a sphere at every D-H frame origin (rviz2 shows the chain)
};

/// The URDF text of the robot file's chain, as describeUrdf (urdf_tree.hpp) lays it out: the
/// file's position and velocity limits on every revolute joint.
std::string toUrdf(const config::RobotConfig& robot, const UrdfOptions& options = {});

}  // namespace teleop::urdf
