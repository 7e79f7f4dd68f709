#include "teleop/config/slave_ik_config.hpp"

#include <stdexcept>
#include <utility>

#include "teleop/config/config_error.hpp"
#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

// The key of each field (the table declares the key's type, bounds and meaning).
const std::pair<const char*, double ik::SlaveIkParams::*> kNumberFields[] = {
    {"orientation_weight", &ik::SlaveIkParams::orientation_weight},
    {"tolerance", &ik::SlaveIkParams::tolerance},
    {"max_step_rad", &ik::SlaveIkParams::max_step_rad},
    {"condition_number_cutoff", &ik::SlaveIkParams::condition_number_cutoff},
    {"damping", &ik::SlaveIkParams::damping},
    {"transpose_gain", &ik::SlaveIkParams::transpose_gain},
    {"singular_threshold", &ik::SlaveIkParams::singular_threshold},
    {"max_damping", &ik::SlaveIkParams::max_damping},
};
const std::pair<const char*, int ik::SlaveIkParams::*> kIntegerFields[] = {
    {"max_iterations", &ik::SlaveIkParams::max_iterations},
    {"max_halvings", &ik::SlaveIkParams::max_halvings},
};

void readInto(const ParameterReader& r, ik::SlaveIkParams& params) {
  if (r.has("method")) params.method = *ik::slaveIkMethodFromString(r.text("method"));
  for (const auto& [key, field] : kNumberFields) r.read(key, params.*field);
  for (const auto& [key, field] : kIntegerFields) r.read(key, params.*field);
}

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
  readInto(ParameterReader(node, "deployment", "slave_station.ik"), params);
  validateAt(params, node.where());
  return params;
}

SlaveIkOverrides readSlaveIkOverrides(const ConfigNode& node) {
  const ParameterReader r(node, "scenario", "slave_ik");
  SlaveIkOverrides overrides;
  overrides.where = node.where();
  readInto(r, overrides.values);
  for (const Parameter& p : r.section().parameters) {
    if (node.has(p.key)) overrides.keys.push_back(p.key);
  }
  return overrides;
}

ik::SlaveIkParams applySlaveIkOverrides(const SlaveIkOverrides& overrides, ik::SlaveIkParams base) {
  for (const std::string& key : overrides.keys) {
    if (key == "method") base.method = overrides.values.method;
    for (const auto& [name, field] : kNumberFields)
      if (key == name) base.*field = overrides.values.*field;
    for (const auto& [name, field] : kIntegerFields)
      if (key == name) base.*field = overrides.values.*field;
  }
  validateAt(base, overrides.where);
  return base;
}

}  // namespace teleop::config
