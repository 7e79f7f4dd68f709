#pragma once
#include "teleop/config/config_node.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::config {

/// Reads the scaling and indexing of a deployment: scale_translation, scale_rotation (C of eq
/// 4.3) and the index rotation, either `index_rpy_deg: [roll, pitch, yaw]` (fixed axes,
/// R = Rz Ry Rx, master base in slave base) or `index_rotation: [[r11, r12, r13], ...]`.
mapping::MappingParams readMappingParams(const ConfigNode& node);

}  // namespace teleop::config
