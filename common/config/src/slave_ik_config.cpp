#include "teleop/config/slave_ik_config.hpp"

#include <stdexcept>

namespace teleop::config {

ik::SlaveIkParams readSlaveIkParams(const ConfigNode& node, const ik::SlaveIkParams& defaults) {
  node.allowOnlyKeys({"method", "orientation_weight", "tolerance", "max_iterations", "max_step_rad",
                      "condition_number_cutoff", "max_halvings", "damping", "transpose_gain",
                      "singular_threshold", "max_damping"});
  ik::SlaveIkParams params = defaults;
  if (node.has("method")) {
    const ConfigNode method = node["method"];
    const auto parsed = ik::slaveIkMethodFromString(method.asString());
    if (!parsed) method.fail("unknown IK method '" + method.asString() + "'", "pinv, dls, transpose or adaptive_dls");
    params.method = *parsed;
  }
  params.orientation_weight = node.getDouble("orientation_weight", params.orientation_weight, 0.0, 100.0);
  params.tolerance = node.getDouble("tolerance", params.tolerance, 1e-12, 1.0);
  params.max_iterations = node.getInt("max_iterations", params.max_iterations, 1, 100000);
  params.max_step_rad = node.getDouble("max_step_rad", params.max_step_rad, 1e-6, 3.2);
  params.condition_number_cutoff = node.getDouble("condition_number_cutoff", params.condition_number_cutoff, 1.0, 1e12);
  params.max_halvings = node.getInt("max_halvings", params.max_halvings, 0, 60);
  params.damping = node.getDouble("damping", params.damping, 0.0, 1e3);
  params.transpose_gain = node.getDouble("transpose_gain", params.transpose_gain, 0.0, 1.0);
  params.singular_threshold = node.getDouble("singular_threshold", params.singular_threshold, 0.0, 1e3);
  params.max_damping = node.getDouble("max_damping", params.max_damping, 0.0, 1e3);
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return params;
}

}  // namespace teleop::config
