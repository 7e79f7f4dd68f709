#include "teleop/config/deployment_config.hpp"

#include <filesystem>

#include "teleop/config/mapping_config.hpp"
#include "teleop/config/slave_ik_config.hpp"

namespace teleop::config {
namespace {

std::string existingFile(const ConfigNode& node, const std::string& deployment_path) {
  const std::string path = resolvePath(deployment_path, node.asString());
  if (!std::filesystem::is_regular_file(path)) node.fail("file '" + path + "' does not exist", "a readable file");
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
                      "master_timeout_s", "slave_name", "status_rate_hz"});
  MapperConfig mapper;
  mapper.mapping = readMappingParams(node);
  mapper.placement = node.getString("placement", mapper.placement);
  if (mapper.placement != "master" && mapper.placement != "slave") {
    node["placement"].fail("unknown placement '" + mapper.placement + "'", "master or slave");
  }
  mapper.master_timeout_s = node.getDouble("master_timeout_s", mapper.master_timeout_s, 1e-3, 10.0);
  mapper.slave_name = node.getString("slave_name", mapper.slave_name);
  mapper.status_rate_hz = node.getDouble("status_rate_hz", mapper.status_rate_hz, 0.1, 1000.0);
  return mapper;
}

SlaveStationConfig readSlave(const ConfigNode& node) {
  node.allowOnlyKeys({"rate_hz", "ik", "command_timeout_s", "max_command_age_s", "max_resume_jump_m", "driver",
                      "time_constant_s", "status_rate_hz"});
  SlaveStationConfig slave;
  slave.rate_hz = node.getDouble("rate_hz", slave.rate_hz, 1.0, 10000.0);
  if (node.has("ik")) slave.ik = readSlaveIkParams(node["ik"]);
  slave.command_timeout_s = node.getDouble("command_timeout_s", slave.command_timeout_s, 1e-3, 10.0);
  slave.max_command_age_s = node.getDouble("max_command_age_s", slave.max_command_age_s, 1e-3, 10.0);
  slave.max_resume_jump_m = node.getDouble("max_resume_jump_m", slave.max_resume_jump_m, 0.0, 1.0);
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

DeploymentConfig loadDeployment(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path);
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
