#pragma once
#include <string>

#include "teleop/config/config_node.hpp"
#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::config {

/// master_station section.
struct MasterStationConfig {
  double rate_hz = 100.0;           ///< JointState publish rate (the seed's 10 ms step)
  std::string driver = "sim";       ///< sim | replay
  std::string replay_file;          ///< CSV t_ns,seq,q1..qN for the replay driver
  std::string constraints_file;     ///< MasterIkParams file for the sim driver
  double status_rate_hz = 10.0;
};

/// mapper section.
struct MapperConfig {
  mapping::MappingParams mapping;   ///< scale C and indexing (eq 4.3)
  std::string placement = "master"; ///< which host runs the mapper: master | slave (deployment record)
  double master_timeout_s = 0.1;    ///< no master sample for this long: stop commanding
  std::string slave_name = "slave"; ///< the slave station whose Status triggers re-anchoring
  double status_rate_hz = 10.0;
};

/// slave_station section.
struct SlaveStationConfig {
  double rate_hz = 100.0;            ///< control and JointState publish rate
  ik::SlaveIkParams ik;              ///< DLS by default
  double command_timeout_s = 0.1;    ///< no valid command for this long: hold still
  double max_command_age_s = 0.25;   ///< commands whose master sample is older are stale
  double max_resume_jump_m = 0.005;  ///< a target farther than this from the EE after a hold is refused
  std::string driver = "sim";        ///< sim (hydraulic-like lag) | kinematic (no lag, as the seed's simulation) | hardware later
  double time_constant_s = 0.03;     ///< sim: first-order lag of each joint [s]
  double status_rate_hz = 10.0;
};

/// A deployment file under config/deployments/: where every station finds its robots, its
/// DDS settings and its per-deployment tuning. Paths inside are relative to the file.
struct DeploymentConfig {
  std::string path;
  ConfigNode root;  ///< kept for sections read by higher layers (transport)
  std::string master_robot_file;
  std::string slave_robot_file;
  MasterStationConfig master;
  MapperConfig mapper;
  SlaveStationConfig slave;
};

/// Loads and validates a deployment file. Throws ConfigError.
DeploymentConfig loadDeployment(const std::string& path);

/// `relative` resolved against the directory of `file` (absolute paths are kept).
std::string resolvePath(const std::string& file, const std::string& relative);

}  // namespace teleop::config
