#pragma once
#include "teleop/config/parameter_reader.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::config {

/// Reads the scaling and indexing keys of a deployment's mapper section: scale_translation,
/// scale_rotation (C of eq 4.3) and the index rotation, either `index_rpy_deg: [roll, pitch, yaw]`
/// (fixed axes, R = Rz Ry Rx, master base in slave base) or `index_rotation: [[r11, r12, r13], ...]`.
mapping::MappingParams readMappingParams(const ParameterReader& mapper);

}  // namespace teleop::config
