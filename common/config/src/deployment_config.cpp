#include "teleop/config/deployment_config.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "teleop/config/mapping_config.hpp"
#include "teleop/config/parameter_reader.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::config {
namespace {

const std::string kFile = "deployment";

// Rules across keys (reorder needs a delay, delay + 3 jitter within the bound) are
// ImpairmentParams::validate(), applied with the section's location when a process reads it.
transport::ImpairmentParams readImpairment(const ConfigNode& node) {
  transport::ImpairmentParams p;
  ParameterReader(node, kFile, "transport.impairment").readDeclared(p);
  return p;
}

// transport.security: the word 'open', or the PKI's location and file names (no default: every
// deployment says which).
SecuritySettings readSecurity(const ConfigNode& node) {
  SecuritySettings security;
  if (!node.has("protection") && !node.has("pki_dir")) {
    std::string word;
    try {
      word = node.asString();
    } catch (const ConfigError&) {
      // a map without the required keys: reported below
    }
    if (word == "open") return security;
    if (!word.empty())
      node.fail("'" + word + "'", "'open' or a map with protection, pki_dir, ... (docs/security.md)");
  }
  const ParameterReader r(node, kFile, "transport.security");
  security.open = false;
  r.readDeclared(security);
  if (r.has("pki_dir")) {
    security.pki_dir = resolvePath(node["pki_dir"].file(), r.text("pki_dir"));
  } else {
    try {
      (void)node["pki_dir"];
    } catch (const ConfigError& e) {
      security.pki_dir_missing = e.what();
    }
  }
  const ConfigNode identities = r["identities"];
  security.identities_where = identities.where();
  security.identities = identities.keys();
  return security;
}

// <station>.realtime: cpus is a list of any length, checked here.
RealtimeSettings readRealtime(const ConfigNode& node, const std::string& path) {
  const ParameterReader r(node, kFile, path);
  RealtimeSettings realtime;
  r.readDeclared(realtime);
  if (r.has("cpus")) {
    for (const ConfigNode& cpu : r["cpus"].elements(0, 1024)) realtime.cpus.push_back(cpu.asInt(0, 1023));
  }
  return realtime;
}

driver::DriverThreadSettings readDriverThread(const ConfigNode& node, const std::string& path) {
  const ParameterReader r(node, kFile, path);
  driver::DriverThreadSettings thread;
  r.readDeclared(thread);
  if (r.has("cpus")) {
    for (const ConfigNode& cpu : r["cpus"].elements(0, 1024)) thread.cpus.push_back(cpu.asInt(0, 1023));
  }
  return thread;
}

TransportSettings readTransport(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "transport");
  TransportSettings transport;
  r.readDeclared(transport);
  if (r.has("impairment")) {
    transport.impairment = readImpairment(r["impairment"]);
    transport.impairment_where = r["impairment"].where();
  }
  transport.security = readSecurity(r["security"]);
  if (r.has("open_scope")) {
    if (!transport.security.open) {
      r["open_scope"].fail("'" + transport.open_scope + "' on a secured deployment",
                           "no open_scope: it applies only with 'security: open' (docs/security.md)");
    }
  }
  return transport;
}

// driver: plugin's keys (both stations): the plugin's name or path (a relative path is the
// deployment file's) and its params as text; neither key with a built-in driver.
void readDriverPlugin(const ParameterReader& r, const ConfigNode& node, const std::string& driver,
                      std::string& plugin, std::vector<std::pair<std::string, std::string>>& params) {
  if (driver == "plugin") {
    if (!r.has("driver_plugin"))
      node.fail("driver: plugin names no driver_plugin", "driver_plugin: NAME or PATH");
    plugin = r.text("driver_plugin");
    if (plugin.find('/') != std::string::npos && plugin.front() != '/')
      plugin = (std::filesystem::path(node.file()).parent_path() / plugin).lexically_normal().string();
  } else if (r.has("driver_plugin") || r.has("driver_params")) {
    node.fail("driver_plugin and driver_params are for driver: plugin (driver is " + driver + ")",
              "driver: plugin, or neither key");
  }
  if (r.has("driver_params")) {
    const ConfigNode map = r["driver_params"];
    for (const std::string& key : map.keys()) params.emplace_back(key, map[key].asString());
  }
}

MasterStationConfig readMaster(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "master_station");
  MasterStationConfig master;
  r.readDeclared(master);
  if (master.driver == "replay") master.replay_file = r.text("replay_file");
  readDriverPlugin(r, node, master.driver, master.driver_plugin, master.driver_params);
  if (r.has("realtime")) master.realtime = readRealtime(r["realtime"], "master_station.realtime");
  return master;
}

MapperConfig readMapper(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "mapper");
  MapperConfig mapper;
  mapper.mapping = readMappingParams(r);
  r.readDeclared(mapper);
  if (r.has("realtime")) mapper.realtime = readRealtime(r["realtime"], "mapper.realtime");
  return mapper;
}

SlaveStationConfig readSlave(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "slave_station");
  SlaveStationConfig slave;
  r.readDeclared(slave);
  if (r.has("ik")) slave.ik = readSlaveIkParams(r["ik"]);
  if (slave.max_cycle_rate_hz < slave.rate_hz) {
    node["max_cycle_rate_hz"].fail("is below rate_hz (" + std::to_string(slave.rate_hz) + ")",
                                   "a ceiling >= rate_hz");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (slave.workspace_min_m[i] >= slave.workspace_max_m[i]) {
      node.fail("workspace_min_m is not below workspace_max_m on axis " + std::to_string(i),
                "a box with min < max on every axis");
    }
  }
  if (r.has("sim_start_deg")) {
    // One per joint of the slave robot: the station checks the count and the limits against it.
    const Parameter& declared = r.section().at("sim_start_deg");
    for (const ConfigNode& value : r["sim_start_deg"].elements(1, kin::kMaxJoints)) {
      slave.sim_start_q.push_back(value.asDouble(declared.min->value, declared.max->value) * M_PI / 180.0);
    }
  }
  readDriverPlugin(r, node, slave.driver, slave.driver_plugin, slave.driver_params);
  if (r.has("driver_thread")) {
    const ConfigNode thread = r["driver_thread"];
    slave.driver_thread = readDriverThread(thread, "slave_station.driver_thread");
    // The station renews its set-point once per cycle: a shorter age would expire every one.
    if (std::chrono::duration<double>(slave.driver_thread->setpoint_max_age).count() < 2.0 / slave.rate_hz) {
      (thread.has("setpoint_max_age_s") ? thread["setpoint_max_age_s"] : thread)
          .fail("setpoint_max_age_s is shorter than two of the station's cycles (rate_hz " +
                    std::to_string(slave.rate_hz) + ")",
                "setpoint_max_age_s >= 2 / rate_hz seconds");
    }
  }
  if (r.has("realtime")) slave.realtime = readRealtime(r["realtime"], "slave_station.realtime");
  return slave;
}

}  // namespace

std::optional<std::string> rosNamespace(const std::string& text) {
  const std::string name = !text.empty() && text.front() == '/' ? text.substr(1) : text;
  if (name.empty()) return name;  // "/": the root namespace
  bool segment_start = true;
  for (char c : name) {
    if (c == '/') {
      if (segment_start) return std::nullopt;  // an empty segment or a trailing '/'
      segment_start = true;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      if (segment_start && std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
      segment_start = false;
    } else {
      return std::nullopt;
    }
  }
  if (segment_start) return std::nullopt;
  return name;
}

namespace {

Ros2MirrorSettings readRos2Mirror(const ConfigNode& node) {
  const ParameterReader r(node, kFile, "ros2_mirror");
  Ros2MirrorSettings mirror;
  r.readDeclared(mirror);
  if (r.has("namespace")) {
    const std::string text = r.text("namespace");
    const std::optional<std::string> name = rosNamespace(text);
    if (!name) r["namespace"].fail("'" + text + "' is not a ROS 2 namespace", kRosNamespaceExpected);
    mirror.ros_namespace = *name;
  }
  return mirror;
}

}  // namespace

DeploymentConfig loadDeployment(const std::string& path) {
  return readDeployment(ConfigNode::loadFile(path));
}

DeploymentConfig readDeployment(const ConfigNode& root) {
  const ParameterReader r(root, kFile, "");
  const ParameterReader robots(r["robots"], kFile, "robots");
  DeploymentConfig deployment;
  deployment.path = root.file();
  robots.readDeclared(deployment);
  deployment.master = readMaster(r["master_station"]);
  deployment.mapper = readMapper(r["mapper"]);
  deployment.slave = readSlave(r["slave_station"]);
  deployment.transport = readTransport(r["transport"]);
  if (r.has("force_feedback")) {
    ParameterReader(r["force_feedback"], kFile, "force_feedback").readDeclared(deployment.force_feedback);
  }
  if (r.has("ros2_mirror")) {
    deployment.ros2_mirror = readRos2Mirror(r["ros2_mirror"]);
    if (deployment.ros2_mirror.enabled &&
        deployment.ros2_mirror.domain_id == deployment.transport.domain_id) {
      r["ros2_mirror"]["domain_id"].fail(
          "the mirror's domain is the deployment's own (transport.domain_id " +
              std::to_string(deployment.transport.domain_id) + ")",
          "another domain: the mirror's is open and must not be the secured system's");
    }
  }
  return deployment;
}

}  // namespace teleop::config
