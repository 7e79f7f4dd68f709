#include "teleop/config/slave_ik_config.hpp"

#include <stdexcept>

#include "teleop/config/config_error.hpp"
#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

// The table's bounds lie within the solver's preconditions (parameter_table_test proves it for
// each key alone); combinations are checked here, naming the section.
void validateAt(const ik::SlaveIkParams& params, const std::string& where) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + e.what());
  }
}

}  // namespace

ik::SlaveIkParams readSlaveIkParams(const ConfigNode& node, const ik::SlaveIkParams& defaults) {
  ik::SlaveIkParams params = defaults;
  ParameterReader(node, "deployment", "slave_station.ik").readDeclared(params);
  validateAt(params, node.where());
  return params;
}

SlaveIkOverrides readSlaveIkOverrides(const ConfigNode& node) {
  const ParameterReader r(node, "scenario", "slave_ik");
  ik::SlaveIkParams checked;
  r.readDeclared(checked);  // every key's type and bounds, at load time
  SlaveIkOverrides overrides;
  overrides.node = std::make_shared<const ConfigNode>(node);
  return overrides;
}

ik::SlaveIkParams applySlaveIkOverrides(const SlaveIkOverrides& overrides, ik::SlaveIkParams base) {
  ParameterReader(*overrides.node, "scenario", "slave_ik").readDeclared(base);  // the keys it gives
  validateAt(base, overrides.node->where());
  return base;
}

}  // namespace teleop::config
