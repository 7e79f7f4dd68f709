#include "teleop/config/scenario_config.hpp"

#include <array>
#include <cmath>

#include "teleop/config/parameter_reader.hpp"

namespace teleop::config {
namespace {

/// A segment faster than this [m/s] is a typo, not an operator's motion.
constexpr double kMaxSegmentSpeed = 0.5;

/// A key of `count` joint angles in degrees, as radians, with the key's place for later errors.
void readJointDegrees(const ParameterReader& r, const std::string& key, std::size_t count,
                      std::optional<std::vector<double>>& q, std::string& where) {
  if (!r.has(key)) return;
  const ConfigNode node = r[key];
  q = node.asDoubles(count);
  for (double& v : *q) v *= M_PI / 180.0;
  where = node.where();
}

}  // namespace

ScenarioConfig loadScenario(const std::string& path) { return readScenario(ConfigNode::loadFile(path)); }

ScenarioConfig readScenario(const ConfigNode& root) {
  const ParameterReader r(root, "scenario", "");
  ScenarioConfig scenario;
  scenario.source_path = root.file();
  scenario.name = r.text("name");
  r.read("description", scenario.description);
  r.read("seed_reference", scenario.seed_reference);
  r.readDeclared(scenario);
  for (const ConfigNode& node : r["trajectory"].elements(1, 100)) {
    const ParameterReader segment_reader(node, "scenario", "trajectory[]");
    TrajectorySegment segment;
    std::array<double, 3> v{0.0, 0.0, 0.0};
    segment_reader.read("velocity_m_s", v);
    segment.velocity_base = Eigen::Vector3d(v[0], v[1], v[2]);
    if (segment.velocity_base.norm() > kMaxSegmentSpeed) {
      node["velocity_m_s"].fail("is faster than 0.5 m/s", "an operator-like speed");
    }
    segment.duration_s = segment_reader.number("duration_s");
    scenario.trajectory.push_back(segment);
  }
  const std::string constraint = r.text("constraint");  // one of the declared words
  for (const ConstraintWord& w : kScenarioConstraintWords)
    if (constraint == w.word) scenario.constraint = w.constraint;
  if (r.has("master_law"))
    scenario.master_law = ik::masterIkLawFromString(r.text("master_law"));  // a declared word
  if (r.has("slave_ik")) scenario.slave_ik = readSlaveIkOverrides(r["slave_ik"]);
  if (r.has("slave_driver")) {
    std::string driver;
    r.read("slave_driver", driver);
    scenario.slave_driver = driver;
  }
  readJointDegrees(r, "slave_start_deg", 6, scenario.slave_start_q, scenario.slave_start_where);  // the Titan's 6
  if (r.has("contact")) {
    scenario.contact_where = r["contact"].where();
    for (const ConfigNode& node : r["contact"].elements(1, bilateral::ContactEnvironment::kMaxPlanes)) {
      const ParameterReader plane_reader(node, "scenario", "contact[]");
      bilateral::ContactPlane plane;
      plane_reader.read("point_m", plane.point_base);
      plane_reader.read("normal", plane.normal_base);
      // Any direction will do for the normal: it is made unit here (a zero one is refused).
      if (!(plane.normal_base.norm() > 1e-9)) node["normal"].fail("is a zero vector", "a direction into free space");
      plane.normal_base.normalize();
      plane_reader.read("stiffness_n_m", plane.stiffness);
      plane_reader.read("damping_n_s_m", plane.damping);
      scenario.contact.push_back(plane);
    }
  }
  readJointDegrees(r, "master_initial_deg", 7, scenario.master_initial_q,
                   scenario.master_initial_where);  // the WAM's 7 joints
  return scenario;
}

namespace {

/// A scenario's start joints [rad] checked against the robot: its joint count and position limits.
/// `where` is the key's "file:line:col: key '...': " for the error.
kin::JointVector checkedStart(const std::vector<double>& q, const std::string& where, const RobotConfig& robot) {
  auto fail = [&](const std::string& problem, const std::string& expected) {
    throw ConfigError(where + problem + " (expected " + expected + ")");
  };
  if (static_cast<int>(q.size()) != robot.model.jointCount())
    fail("has " + std::to_string(q.size()) + " joints",
         std::to_string(robot.model.jointCount()) + " joints of robot '" + robot.model.name() + "'");
  kin::JointVector out(robot.model.jointCount());
  for (int j = 0; j < robot.model.jointCount(); ++j) {
    const kin::JointLimits& lim = robot.model.limits(j);
    if (q[j] < lim.position_min || q[j] > lim.position_max)
      fail("joint " + std::to_string(j + 1) + " at " + std::to_string(q[j] * 180.0 / M_PI) + " deg",
           "within the joint limits of " + robot.source_path);
    out[j] = q[j];
  }
  return out;
}

}  // namespace

kin::JointVector masterStartOf(const ScenarioConfig& scenario, const RobotConfig& robot) {
  if (!scenario.master_initial_q) return robot.initial_q;
  return checkedStart(*scenario.master_initial_q, scenario.master_initial_where, robot);
}

std::optional<kin::JointVector> slaveStartOf(const ScenarioConfig& scenario, const RobotConfig& robot) {
  if (!scenario.slave_start_q) return std::nullopt;
  return checkedStart(*scenario.slave_start_q, scenario.slave_start_where, robot);
}

ik::MasterIkParams applyScenario(const ScenarioConfig& scenario, ik::MasterIkParams params) {
  params.joint_limit.enabled = scenario.constraint == ik::MasterConstraint::kJointLimit;
  params.obstacle.enabled = scenario.constraint == ik::MasterConstraint::kObstacle;
  params.joint_volume.enabled = scenario.constraint == ik::MasterConstraint::kJointVolume;
  if (scenario.master_law) params.law = *scenario.master_law;
  return params;
}

}  // namespace teleop::config
