#include "teleop/config/master_ik_config.hpp"

#include <cmath>
#include <stdexcept>

namespace teleop::config {
namespace {

Eigen::Vector3d readVector3(const ConfigNode& node) {
  const std::vector<double> v = node.asDoubles(3);
  return {v[0], v[1], v[2]};
}

void readJointLimit(const ConfigNode& node, ik::JointLimitConstraintParams& p) {
  node.allowOnlyKeys({"enabled", "joint_index", "side", "limit_deg", "threshold_deg", "activation_margin_deg",
                      "release_margin_deg", "gain", "correction_limit_deg", "blend_width_deg"});
  constexpr double kDegToRad = M_PI / 180.0;
  p.enabled = node.getBool("enabled", p.enabled);
  p.joint_index = node.getInt("joint_index", p.joint_index, 0, 11);
  if (node.has("side")) {
    const ConfigNode side = node["side"];
    const auto parsed = ik::jointLimitSideFromString(side.asString());
    if (!parsed) side.fail("unknown side '" + side.asString() + "'", "lower or upper");
    p.side = *parsed;
  }
  p.limit = node.getDouble("limit_deg", p.limit / kDegToRad, -720.0, 720.0) * kDegToRad;
  p.threshold = node.getDouble("threshold_deg", p.threshold / kDegToRad, 0.0, 360.0) * kDegToRad;
  p.activation_margin = node.getDouble("activation_margin_deg", p.activation_margin / kDegToRad, -360.0, 0.0) * kDegToRad;
  p.release_margin = node.getDouble("release_margin_deg", p.release_margin / kDegToRad, 0.0, 360.0) * kDegToRad;
  p.gain = node.getDouble("gain", p.gain, 0.0, 1e9);
  p.correction_limit = node.getDouble("correction_limit_deg", p.correction_limit / kDegToRad, 0.0, 360.0) * kDegToRad;
  p.blend_width = node.getDouble("blend_width_deg", p.blend_width / kDegToRad, 0.0, 360.0) * kDegToRad;
}

void readObstacle(const ConfigNode& node, ik::ObstacleConstraintParams& p) {
  node.allowOnlyKeys({"enabled", "centre_base", "radius", "line_frame", "point_distance", "activation_margin",
                      "release_margin", "gain", "correction_limit", "blend_width"});
  p.enabled = node.getBool("enabled", p.enabled);
  if (node.has("centre_base")) p.centre_base = readVector3(node["centre_base"]);
  p.radius = node.getDouble("radius", p.radius, 0.0, 10.0);
  p.line_frame = node.getInt("line_frame", p.line_frame, 1, 24);
  p.point_distance = node.getDouble("point_distance", p.point_distance, 0.0, 10.0);
  p.activation_margin = node.getDouble("activation_margin", p.activation_margin, -10.0, 0.0);
  p.release_margin = node.getDouble("release_margin", p.release_margin, 0.0, 10.0);
  p.gain = node.getDouble("gain", p.gain, 0.0, 1e9);
  p.correction_limit = node.getDouble("correction_limit", p.correction_limit, 0.0, 10.0);
  p.blend_width = node.getDouble("blend_width", p.blend_width, 0.0, 10.0);
}

void readJointVolume(const ConfigNode& node, ik::JointVolumeConstraintParams& p) {
  node.allowOnlyKeys({"enabled", "frame", "radius", "activation_margin", "release_margin", "gain", "correction_limit",
                      "blend_width"});
  p.enabled = node.getBool("enabled", p.enabled);
  p.frame = node.getInt("frame", p.frame, 1, 24);
  p.radius = node.getDouble("radius", p.radius, 0.0, 10.0);
  p.activation_margin = node.getDouble("activation_margin", p.activation_margin, -10.0, 0.0);
  p.release_margin = node.getDouble("release_margin", p.release_margin, 0.0, 10.0);
  p.gain = node.getDouble("gain", p.gain, 0.0, 1e9);
  p.correction_limit = node.getDouble("correction_limit", p.correction_limit, 0.0, 10.0);
  p.blend_width = node.getDouble("blend_width", p.blend_width, 0.0, 10.0);
}

}  // namespace

ik::MasterIkParams readMasterIkParams(const ConfigNode& node) {
  node.allowOnlyKeys({"law", "alpha", "position_gain", "orientation_gain", "substeps", "damping", "constraint_weight",
                      "velocity_limit_scale", "max_ee_speed", "activation",
                      "position_tolerance", "orientation_tolerance", "joint_limit", "obstacle", "joint_volume"});
  ik::MasterIkParams p;
  if (node.has("law")) {
    const ConfigNode law = node["law"];
    const auto parsed = ik::masterIkLawFromString(law.asString());
    if (!parsed) law.fail("unknown law '" + law.asString() + "'", "transpose or dls");
    p.law = *parsed;
  }
  p.alpha = node.getDouble("alpha", p.alpha, 0.0, 1e6);
  p.position_gain = node.getDouble("position_gain", p.position_gain, 0.0, 1e9);
  p.orientation_gain = node.getDouble("orientation_gain", p.orientation_gain, 0.0, 1e9);
  p.substeps = node.getInt("substeps", p.substeps, 1, 10000);
  p.damping = node.getDouble("damping", p.damping, 0.0, 1e3);
  p.constraint_weight = node.getDouble("constraint_weight", p.constraint_weight, 0.0, 1e6);
  p.velocity_limit_scale = node.getDouble("velocity_limit_scale", p.velocity_limit_scale, 0.0, 1.0);
  p.max_ee_speed = node.getDouble("max_ee_speed", p.max_ee_speed, 0.0, 100.0);
  if (node.has("activation")) {
    const ConfigNode activation = node["activation"];
    const auto parsed = ik::constraintActivationFromString(activation.asString());
    if (!parsed) activation.fail("unknown activation '" + activation.asString() + "'", "switch or blend");
    p.activation = *parsed;
  }
  p.position_tolerance = node.getDouble("position_tolerance", p.position_tolerance, 0.0, 1.0);
  p.orientation_tolerance = node.getDouble("orientation_tolerance", p.orientation_tolerance, 0.0, 3.2);
  if (node.has("joint_limit")) readJointLimit(node["joint_limit"], p.joint_limit);
  if (node.has("obstacle")) readObstacle(node["obstacle"], p.obstacle);
  if (node.has("joint_volume")) readJointVolume(node["joint_volume"], p.joint_volume);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return p;
}

ik::MasterIkParams loadMasterIkParams(const std::string& path) { return readMasterIkParams(ConfigNode::loadFile(path)); }

}  // namespace teleop::config
