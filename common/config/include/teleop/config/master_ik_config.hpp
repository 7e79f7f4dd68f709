#pragma once
#include <string>

#include "teleop/config/config_node.hpp"
#include "teleop/ik/master_ik_params.hpp"

namespace teleop::config {

/// Reads a master IK / constraints file (config/master/wam_constraints.yaml): keys named after
/// the MasterIkParams fields, with joint_limit, obstacle and joint_volume sections. Validates.
ik::MasterIkParams readMasterIkParams(const ConfigNode& node);
ik::MasterIkParams loadMasterIkParams(const std::string& path);

}  // namespace teleop::config
