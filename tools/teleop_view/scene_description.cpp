#include "scene_description.hpp"

#include <filesystem>

#include "teleop/config/master_ik_config.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::view {
namespace {

namespace fs = std::filesystem;

/// `file` relative to `folder` (both as the config layer named them), or its base name when
/// it is not below any common root: no absolute path reaches the page.
std::string relativeTo(const std::string& file, const fs::path& folder) {
  const fs::path normal = fs::absolute(file).lexically_normal();
  const fs::path relative = normal.lexically_relative(fs::absolute(folder).lexically_normal());
  return relative.empty() || relative.is_absolute() ? normal.filename().string() : relative.string();
}

nlohmann::json robotJson(const config::RobotConfig& robot, const fs::path& deployment_folder) {
  nlohmann::json dh = nlohmann::json::array();
  for (const kin::DhRow& row : robot.model.rows()) {
    dh.push_back({{"frame", row.frame}, {"a", row.a}, {"alpha", row.alpha}, {"d", row.d},
                  {"theta_offset", row.theta_offset}, {"joint", row.joint}});
  }
  nlohmann::json limits = nlohmann::json::array();
  for (const kin::JointLimits& l : robot.model.limits()) limits.push_back({l.position_min, l.position_max});
  std::vector<double> initial(robot.initial_q.data(), robot.initial_q.data() + robot.initial_q.size());
  return {{"name", robot.model.name()},
          {"file", relativeTo(robot.source_path, deployment_folder)},
          {"dh", dh},
          {"joint_names", robot.joint_names},
          {"limits", limits},
          {"initial_q", initial}};
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json describeScene(const config::DeploymentConfig& deployment, const config::RobotConfig& master,
                             const config::RobotConfig& slave, const std::optional<config::ScenarioConfig>& scenario) {
  const auto& r = deployment.mapper.mapping.slave_base_R_master_base;
  const fs::path deployment_folder = fs::path(deployment.path).parent_path();
  nlohmann::json scene = {
      {"master", robotJson(master, deployment_folder)},
      {"slave", robotJson(slave, deployment_folder)},
      {"slave_base_R_master_base",
       {{r(0, 0), r(0, 1), r(0, 2)}, {r(1, 0), r(1, 1), r(1, 2)}, {r(2, 0), r(2, 1), r(2, 2)}}},
      {"scale_translation", deployment.mapper.mapping.scale_translation},
      {"deployment", fs::path(deployment.path).filename().string()},
      {"spheres", nlohmann::json::array()}};
  if (!scenario) return scene;
  scene["scenario"] = {{"name", scenario->name},
                       {"file", fs::path(scenario->source_path).filename().string()},
                       {"constraint", ik::toString(scenario->constraint)}};
  const ik::MasterIkParams params =
      config::applyScenario(*scenario, config::loadMasterIkParams(deployment.master.constraints_file));
  // JVLC: joint four's centre stays within the radius of where it was at the start (MasterIk::reset).
  const kin::JointVector q0 = config::masterStartOf(*scenario, master);
  kin::ChainData data(master.model);
  kin::forwardKinematics(master.model, q0, data);
  const auto& jv = params.joint_volume;
  // Only the sphere of the scenario's own constraint: the other is not in force.
  if (scenario->constraint == ik::MasterConstraint::kJointVolume) {
  scene["spheres"].push_back({{"kind", "jvlc"},
                              {"centre", vec(data.base_T_frame[static_cast<std::size_t>(jv.frame)].translation())},
                              {"radius", jv.radius},
                              {"frame", jv.frame},
                              {"release_margin", jv.release_margin}});
  }
  const auto& ob = params.obstacle;
  if (scenario->constraint == ik::MasterConstraint::kObstacle) {
  scene["spheres"].push_back({{"kind", "obstacle"},
                              {"centre", vec(ob.centre_base)},
                              {"radius", ob.radius},
                              {"line_frame", ob.line_frame},
                              {"point_distance", ob.point_distance},
                              {"release_margin", ob.release_margin}});
  }
  return scene;
}

}  // namespace teleop::view
