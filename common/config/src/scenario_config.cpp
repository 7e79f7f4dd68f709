#include "teleop/config/scenario_config.hpp"

#include <cmath>

namespace teleop::config {

double ScenarioConfig::motionDuration() const {
  double total = 0.0;
  for (const auto& segment : trajectory) total += segment.duration_s;
  return total;
}

double ScenarioConfig::totalDuration() const { return start_delay_s + motionDuration() + settle_s; }

Eigen::Vector3d ScenarioConfig::displacementAt(double t) const {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  double remaining = t - start_delay_s;
  for (const auto& segment : trajectory) {
    if (remaining <= 0.0) break;
    const double used = std::min(remaining, segment.duration_s);
    displacement += segment.velocity_base * used;
    remaining -= used;
  }
  return displacement;
}

ScenarioConfig loadScenario(const std::string& path) { return readScenario(ConfigNode::loadFile(path)); }

ScenarioConfig readScenario(const ConfigNode& root) {
  const std::string& path = root.file();
  root.allowOnlyKeys({"name", "description", "seed_reference", "time_step_s", "start_delay_s", "settle_s",
                      "trajectory", "constraint", "master_law", "slave_ik", "master_initial_deg"});
  ScenarioConfig scenario;
  scenario.source_path = path;
  scenario.name = root["name"].asString();
  scenario.description = root.getString("description", "");
  scenario.seed_reference = root.getString("seed_reference", "");
  scenario.time_step_s = root.getDouble("time_step_s", scenario.time_step_s, 1e-4, 1.0);
  scenario.start_delay_s = root.getDouble("start_delay_s", scenario.start_delay_s, 0.0, 60.0);
  scenario.settle_s = root.getDouble("settle_s", scenario.settle_s, 0.0, 60.0);
  for (const ConfigNode& node : root["trajectory"].elements(1, 100)) {
    node.allowOnlyKeys({"velocity_m_s", "duration_s"});
    TrajectorySegment segment;
    const std::vector<double> v = node["velocity_m_s"].asDoubles(3);
    segment.velocity_base = Eigen::Vector3d(v[0], v[1], v[2]);
    if (segment.velocity_base.norm() > 0.5) node["velocity_m_s"].fail("is faster than 0.5 m/s", "an operator-like speed");
    segment.duration_s = node["duration_s"].asDouble(0.0, 600.0);
    scenario.trajectory.push_back(segment);
  }
  const ConfigNode constraint = root["constraint"];
  const std::string name = constraint.asString();
  if (name == "none") scenario.constraint = ik::MasterConstraint::kNone;
  else if (name == "joint_limit") scenario.constraint = ik::MasterConstraint::kJointLimit;
  else if (name == "obstacle") scenario.constraint = ik::MasterConstraint::kObstacle;
  else if (name == "jvlc") scenario.constraint = ik::MasterConstraint::kJointVolume;
  else constraint.fail("unknown constraint '" + name + "'", "none, joint_limit, obstacle or jvlc");
  if (root.has("master_law")) {
    const ConfigNode law = root["master_law"];
    scenario.master_law = ik::masterIkLawFromString(law.asString());
    if (!scenario.master_law) law.fail("unknown law '" + law.asString() + "'", "transpose or dls");
  }
  if (root.has("slave_ik")) scenario.slave_ik = root["slave_ik"];
  if (root.has("master_initial_deg")) {
    std::vector<double> q = root["master_initial_deg"].asDoubles(7);  // the WAM's 7 joints
    for (double& v : q) v *= M_PI / 180.0;
    scenario.master_initial_q = q;
    scenario.master_initial_node = root["master_initial_deg"];
  }
  return scenario;
}

kin::JointVector masterStartOf(const ScenarioConfig& scenario, const RobotConfig& robot) {
  if (!scenario.master_initial_q) return robot.initial_q;
  const std::vector<double>& q = *scenario.master_initial_q;
  const ConfigNode& node = *scenario.master_initial_node;
  if (static_cast<int>(q.size()) != robot.model.jointCount())
    node.fail("has " + std::to_string(q.size()) + " joints", std::to_string(robot.model.jointCount()) +
                                                                 " joints of robot '" + robot.model.name() + "'");
  kin::JointVector out(robot.model.jointCount());
  for (int j = 0; j < robot.model.jointCount(); ++j) {
    const kin::JointLimits& lim = robot.model.limits(j);
    if (q[j] < lim.position_min || q[j] > lim.position_max)
      node.fail("joint " + std::to_string(j + 1) + " at " + std::to_string(q[j] * 180.0 / M_PI) + " deg",
                "within the joint limits of " + robot.source_path);
    out[j] = q[j];
  }
  return out;
}

ik::MasterIkParams applyScenario(const ScenarioConfig& scenario, ik::MasterIkParams params) {
  params.joint_limit.enabled = scenario.constraint == ik::MasterConstraint::kJointLimit;
  params.obstacle.enabled = scenario.constraint == ik::MasterConstraint::kObstacle;
  params.joint_volume.enabled = scenario.constraint == ik::MasterConstraint::kJointVolume;
  if (scenario.master_law) params.law = *scenario.master_law;
  return params;
}

}  // namespace teleop::config
