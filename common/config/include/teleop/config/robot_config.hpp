#pragma once
#include <string>
#include <vector>

#include "teleop/config/config_node.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::config {

/// A D-H length (a, d) beyond this [m] is a typo, not a robot.
inline constexpr double kMaxDhLength = 10.0;

/// A robot as described by a file under config/robots/: its validated chain model, the names of
/// its joints (q1..qN) and its initial configuration.
struct RobotConfig {
  kin::ChainModel model;
  std::vector<std::string> joint_names;
  kin::JointVector initial_q;  ///< [rad], within the joint limits
  std::string source_path;
};

/// Loads and validates a robot file. Throws ConfigError naming file, line, key, value and what
/// was expected. Set-up only.
RobotConfig loadRobotConfig(const std::string& path);
/// The same from a parsed file (ConfigNode::loadFile or loadString); source_path is root.file().
RobotConfig readRobotConfig(const ConfigNode& root);

}  // namespace teleop::config
