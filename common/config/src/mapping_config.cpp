#include "teleop/config/mapping_config.hpp"

#include <cmath>
#include <stdexcept>

namespace teleop::config {

mapping::MappingParams readMappingParams(const ParameterReader& r) {
  const ConfigNode& node = r.node();
  mapping::MappingParams params;
  r.read("scale_translation", params.scale_translation);
  r.read("scale_rotation", params.scale_rotation);
  if (r.has("index_rpy_deg") && r.has("index_rotation")) {
    node["index_rotation"].fail("given together with index_rpy_deg",
                                "only one of index_rpy_deg, index_rotation");
  }
  if (r.has("index_rpy_deg")) {
    std::array<double, 3> rpy{0.0, 0.0, 0.0};
    r.read("index_rpy_deg", rpy);
    constexpr double kDegToRad = M_PI / 180.0;
    params.slave_base_R_master_base =
        mapping::rotationFromRollPitchYaw(rpy[0] * kDegToRad, rpy[1] * kDegToRad, rpy[2] * kDegToRad);
  } else if (r.has("index_rotation")) {
    const std::vector<ConfigNode> rows = node["index_rotation"].elements(3, 3);
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> row = rows[static_cast<size_t>(i)].asDoubles(3);
      for (int k = 0; k < 3; ++k) params.slave_base_R_master_base(i, k) = row[static_cast<size_t>(k)];
    }
  }
  try {
    mapping::validateMappingParams(params);
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return params;
}

}  // namespace teleop::config
