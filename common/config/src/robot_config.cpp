#include "teleop/config/robot_config.hpp"

#include <cmath>
#include <stdexcept>

#include "teleop/config/config_node.hpp"
#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

kin::DhRow readDhRow(const ConfigNode& node, int expected_joint) {
  const ParameterReader r(node, "robot", "dh[]");
  kin::DhRow row;
  row.frame = r.text("frame");
  row.a = r.number("a");
  row.alpha = r["alpha"].asAngle();
  row.d = r.number("d");
  row.theta_offset = r.has("theta_offset") ? r["theta_offset"].asAngle() : 0.0;
  if (r.has("joint")) {
    const int number = r.integer("joint");
    if (number != expected_joint) {
      r["joint"].fail("joint q" + std::to_string(number) + " out of table order",
                      "q" + std::to_string(expected_joint) + " (joints numbered 1..N in table order)");
    }
    row.joint = number - 1;
  }
  return row;
}

kin::JointLimits readJointLimits(const ConfigNode& node, std::string& name) {
  const ParameterReader r(node, "robot", "joints[]");
  name = r.text("name");
  kin::JointLimits limits;
  r.readDegrees("position_min_deg", limits.position_min);
  r.readDegrees("position_max_deg", limits.position_max);
  if (!(limits.position_min < limits.position_max))
    node["position_max_deg"].fail("is not above position_min_deg", "max > min");
  r.readDegrees("velocity_max_deg_s", limits.velocity_max);
  r.readDegrees("acceleration_max_deg_s2", limits.acceleration_max);  // absent: 0, none declared
  return limits;
}

}  // namespace

RobotConfig loadRobotConfig(const std::string& path) { return readRobotConfig(ConfigNode::loadFile(path)); }

RobotConfig readRobotConfig(const ConfigNode& root) {
  const std::string& path = root.file();
  const ParameterReader r(root, "robot", "");
  const std::string name = r.text("name");

  std::vector<kin::DhRow> rows;
  int joint_count = 0;
  const ConfigNode dh = root["dh"];
  for (const ConfigNode& row_node : dh.elements(1, kin::kMaxRows)) {
    rows.push_back(readDhRow(row_node, joint_count + 1));
    if (!rows.back().isFixed()) ++joint_count;
  }
  if (joint_count == 0) dh.fail("has no joint rows", "at least one row with 'joint'");

  const ConfigNode joints = root["joints"];
  std::vector<kin::JointLimits> limits;
  std::vector<std::string> joint_names;
  for (const ConfigNode& joint_node :
       joints.elements(static_cast<size_t>(joint_count), static_cast<size_t>(joint_count))) {
    std::string joint_name;
    limits.push_back(readJointLimits(joint_node, joint_name));
    joint_names.push_back(joint_name);
  }

  const ConfigNode initial = root["initial_deg"];
  const std::vector<ConfigNode> initial_values =
      initial.elements(static_cast<size_t>(joint_count), static_cast<size_t>(joint_count));
  kin::JointVector initial_q(joint_count);
  for (int j = 0; j < joint_count; ++j) {
    const ConfigNode& value = initial_values[static_cast<size_t>(j)];
    initial_q[j] = value.asDouble() * kDegToRad;
    if (!limits[static_cast<size_t>(j)].contains(initial_q[j])) {
      value.fail("initial position of '" + joint_names[static_cast<size_t>(j)] + "' is outside its limits",
                 "a value within position_min_deg..position_max_deg");
    }
  }

  try {
    return RobotConfig{kin::ChainModel(name, std::move(rows), std::move(limits)), std::move(joint_names),
                       initial_q, path};
  } catch (const std::invalid_argument& e) {
    root.fail(e.what());
  }
}

}  // namespace teleop::config
