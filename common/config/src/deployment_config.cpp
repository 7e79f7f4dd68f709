#include "teleop/config/deployment_config.hpp"

#include <filesystem>
#include <system_error>

#include "config_text.hpp"

#include "teleop/config/mapping_config.hpp"
#include "teleop/config/slave_ik_config.hpp"

namespace teleop::config {
namespace {

std::string existingFile(const ConfigNode& node, const std::string& deployment_path) {
  const std::string path = resolvePath(deployment_path, node.asString());
  // The error_code overload: a name too long for the file system must not throw filesystem_error.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    node.fail("file '" + printable(path, 300) + "' does not exist", "a readable file");
  }
  return path;
}

MasterStationConfig readMaster(const ConfigNode& node, const std::string& path) {
  node.allowOnlyKeys({"rate_hz", "driver", "replay_file", "constraints", "status_rate_hz"});
  MasterStationConfig master;
  master.rate_hz = node.getDouble("rate_hz", master.rate_hz, 1.0, 10000.0);
  master.status_rate_hz = node.getDouble("status_rate_hz", master.status_rate_hz, 0.1, 1000.0);
  master.driver = node.getString("driver", master.driver);
  if (master.driver != "sim" && master.driver != "replay") node["driver"].fail("unknown driver '" + master.driver + "'", "sim or replay");
  if (master.driver == "replay") master.replay_file = existingFile(node["replay_file"], path);
  master.constraints_file = existingFile(node["constraints"], path);
  return master;
}

MapperConfig readMapper(const ConfigNode& node) {
  node.allowOnlyKeys({"scale_translation", "scale_rotation", "index_rpy_deg", "index_rotation", "placement",
                      "master_timeout_s", "slave_name", "status_rate_hz", "max_sample_age_s", "max_clock_skew_s",
                      "slave_state_max_age_s", "master_jump_factor"});
  MapperConfig mapper;
  mapper.mapping = readMappingParams(node);
  mapper.placement = node.getString("placement", mapper.placement);
  if (mapper.placement != "master" && mapper.placement != "slave") {
    node["placement"].fail("unknown placement '" + mapper.placement + "'", "master or slave");
  }
  mapper.master_timeout_s = node.getDouble("master_timeout_s", mapper.master_timeout_s, 1e-3, 10.0);
  mapper.slave_name = node.getString("slave_name", mapper.slave_name);
  mapper.status_rate_hz = node.getDouble("status_rate_hz", mapper.status_rate_hz, 0.1, 1000.0);
  mapper.max_sample_age_s = node.getDouble("max_sample_age_s", mapper.max_sample_age_s, 1e-3, 10.0);
  mapper.max_clock_skew_s = node.getDouble("max_clock_skew_s", mapper.max_clock_skew_s, 0.0, 10.0);
  mapper.slave_state_max_age_s = node.getDouble("slave_state_max_age_s", mapper.slave_state_max_age_s, 1e-3, 10.0);
  mapper.master_jump_factor = node.getDouble("master_jump_factor", mapper.master_jump_factor, 1.0, 100.0);
  return mapper;
}

SlaveStationConfig readSlave(const ConfigNode& node) {
  node.allowOnlyKeys({"rate_hz", "ik", "command_timeout_s", "max_command_age_s", "max_resume_jump_m", "driver",
                      "time_constant_s", "status_rate_hz", "max_cycle_rate_hz", "max_clock_skew_s",
                      "max_resume_angle_rad", "max_ee_speed_m_s", "max_ee_angular_speed_rad_s", "ee_burst_s",
                      "max_tracking_error_m", "workspace_min_m", "workspace_max_m"});
  SlaveStationConfig slave;
  slave.rate_hz = node.getDouble("rate_hz", slave.rate_hz, 1.0, 10000.0);
  if (node.has("ik")) slave.ik = readSlaveIkParams(node["ik"]);
  slave.command_timeout_s = node.getDouble("command_timeout_s", slave.command_timeout_s, 1e-3, 10.0);
  slave.max_command_age_s = node.getDouble("max_command_age_s", slave.max_command_age_s, 1e-3, 10.0);
  slave.max_resume_jump_m = node.getDouble("max_resume_jump_m", slave.max_resume_jump_m, 0.0, 1.0);
  slave.max_cycle_rate_hz = node.getDouble("max_cycle_rate_hz", slave.max_cycle_rate_hz, 1.0, 10000.0);
  if (slave.max_cycle_rate_hz < slave.rate_hz) {
    node["max_cycle_rate_hz"].fail("is below rate_hz (" + std::to_string(slave.rate_hz) + ")", "a ceiling >= rate_hz");
  }
  slave.max_clock_skew_s = node.getDouble("max_clock_skew_s", slave.max_clock_skew_s, 0.0, 10.0);
  slave.max_resume_angle_rad = node.getDouble("max_resume_angle_rad", slave.max_resume_angle_rad, 0.0, 3.2);
  slave.max_ee_speed_m_s = node.getDouble("max_ee_speed_m_s", slave.max_ee_speed_m_s, 1e-3, 10.0);
  slave.max_ee_angular_speed_rad_s =
      node.getDouble("max_ee_angular_speed_rad_s", slave.max_ee_angular_speed_rad_s, 1e-3, 100.0);
  slave.ee_burst_s = node.getDouble("ee_burst_s", slave.ee_burst_s, 0.0, 10.0);
  slave.max_tracking_error_m = node.getDouble("max_tracking_error_m", slave.max_tracking_error_m, 1e-4, 10.0);
  for (const char* key : {"workspace_min_m", "workspace_max_m"}) {
    if (!node.has(key)) continue;
    const std::vector<double> corner = node[key].asDoubles(3);
    auto& target = std::string(key) == "workspace_min_m" ? slave.workspace_min_m : slave.workspace_max_m;
    for (std::size_t i = 0; i < 3; ++i) target[i] = corner[i];
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (slave.workspace_min_m[i] >= slave.workspace_max_m[i]) {
      node.fail("workspace_min_m is not below workspace_max_m on axis " + std::to_string(i),
                "a box with min < max on every axis");
    }
  }
  slave.driver = node.getString("driver", slave.driver);
  if (slave.driver != "sim" && slave.driver != "kinematic")
    node["driver"].fail("unknown driver '" + slave.driver + "'", "sim or kinematic");
  slave.time_constant_s = node.getDouble("time_constant_s", slave.time_constant_s, 0.0, 10.0);
  slave.status_rate_hz = node.getDouble("status_rate_hz", slave.status_rate_hz, 0.1, 1000.0);
  return slave;
}

}  // namespace

std::string resolvePath(const std::string& file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

DeploymentConfig loadDeployment(const std::string& path) { return readDeployment(ConfigNode::loadFile(path)); }

DeploymentConfig readDeployment(const ConfigNode& root) {
  const std::string& path = root.file();
  root.allowOnlyKeys({"description", "transport", "robots", "master_station", "mapper", "slave_station"});
  const ConfigNode robots = root["robots"];
  robots.allowOnlyKeys({"master", "slave"});
  DeploymentConfig deployment{path, root, existingFile(robots["master"], path), existingFile(robots["slave"], path),
                              readMaster(root["master_station"], path), readMapper(root["mapper"]),
                              readSlave(root["slave_station"])};
  (void)root["transport"];  // required; read by the transport layer
  return deployment;
}

}  // namespace teleop::config
