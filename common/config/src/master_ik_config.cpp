#include "teleop/config/master_ik_config.hpp"

#include <stdexcept>

#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

const std::string kFile = "constraints";

// Every key of these sections is bound in the table: one read each.
template <class Params>
void readSection(const ConfigNode& node, const std::string& path, Params& p) {
  ParameterReader(node, kFile, path).readDeclared(p);
}

}  // namespace

ik::MasterIkParams readMasterIkParams(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "");
  ik::MasterIkParams p;
  r.readDeclared(p);
  if (r.has("joint_limit")) readSection(r["joint_limit"], "joint_limit", p.joint_limit);
  if (r.has("obstacle")) readSection(r["obstacle"], "obstacle", p.obstacle);
  if (r.has("joint_volume")) readSection(r["joint_volume"], "joint_volume", p.joint_volume);
  // The table's bounds lie within MasterIk's preconditions (parameter_table_test); kept so that a
  // combination the table cannot express still names the file.
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return p;
}

ik::MasterIkParams loadMasterIkParams(const std::string& path) {
  return readMasterIkParams(ConfigNode::loadFile(path));
}

}  // namespace teleop::config
