#pragma once
#include "teleop/config/config_node.hpp"
#include "teleop/ik/slave_ik_params.hpp"

namespace teleop::config {

/// Reads a slave IK section (keys named after the SlaveIkParams fields; `method` is pinv, dls,
/// transpose or adaptive_dls). Missing keys keep the values of `defaults`. Validates.
ik::SlaveIkParams readSlaveIkParams(const ConfigNode& node, const ik::SlaveIkParams& defaults = {});

}  // namespace teleop::config
