#include "teleop/config/master_ik_config.hpp"

#include <stdexcept>

#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

const std::string kFile = "constraints";

void readJointLimit(const ConfigNode& node, ik::JointLimitConstraintParams& p) {
  const ParameterReader r(node, kFile, "joint_limit");
  r.read("enabled", p.enabled);
  r.read("joint_index", p.joint_index);
  if (r.has("side")) p.side = *ik::jointLimitSideFromString(r.text("side"));
  r.readDegrees("limit_deg", p.limit);
  r.readDegrees("threshold_deg", p.threshold);
  r.readDegrees("activation_margin_deg", p.activation_margin);
  r.readDegrees("release_margin_deg", p.release_margin);
  r.read("gain", p.gain);
  r.readDegrees("correction_limit_deg", p.correction_limit);
  r.readDegrees("blend_width_deg", p.blend_width);
}

/// The keys the obstacle and the joint volume share.
template <class Params>
void readMargins(const ParameterReader& r, Params& p) {
  r.read("radius", p.radius);
  r.read("activation_margin", p.activation_margin);
  r.read("release_margin", p.release_margin);
  r.read("gain", p.gain);
  r.read("correction_limit", p.correction_limit);
  r.read("blend_width", p.blend_width);
}

void readObstacle(const ConfigNode& node, ik::ObstacleConstraintParams& p) {
  const ParameterReader r(node, kFile, "obstacle");
  r.read("enabled", p.enabled);
  r.read("centre_base", p.centre_base);
  r.read("line_frame", p.line_frame);
  r.read("point_distance", p.point_distance);
  readMargins(r, p);
}

void readJointVolume(const ConfigNode& node, ik::JointVolumeConstraintParams& p) {
  const ParameterReader r(node, kFile, "joint_volume");
  r.read("enabled", p.enabled);
  r.read("frame", p.frame);
  readMargins(r, p);
}

}  // namespace

ik::MasterIkParams readMasterIkParams(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "");
  ik::MasterIkParams p;
  if (r.has("law")) p.law = *ik::masterIkLawFromString(r.text("law"));
  r.read("alpha", p.alpha);
  r.read("position_gain", p.position_gain);
  r.read("orientation_gain", p.orientation_gain);
  r.read("substeps", p.substeps);
  r.read("damping", p.damping);
  r.read("constraint_weight", p.constraint_weight);
  r.read("velocity_limit_scale", p.velocity_limit_scale);
  r.read("max_ee_speed", p.max_ee_speed);
  if (r.has("activation")) p.activation = *ik::constraintActivationFromString(r.text("activation"));
  r.read("position_tolerance", p.position_tolerance);
  r.read("orientation_tolerance", p.orientation_tolerance);
  if (r.has("joint_limit")) readJointLimit(r["joint_limit"], p.joint_limit);
  if (r.has("obstacle")) readObstacle(r["obstacle"], p.obstacle);
  if (r.has("joint_volume")) readJointVolume(r["joint_volume"], p.joint_volume);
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
