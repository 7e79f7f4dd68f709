#pragma once
#include <array>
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
  double master_timeout_s = 0.25;   ///< no master sample for this long: stop commanding
  std::string slave_name = "slave"; ///< the slave station whose Status triggers re-anchoring
  double status_rate_hz = 10.0;
  double max_sample_age_s = 0.25;   ///< master/slave samples whose source is older are stale
  double max_clock_skew_s = 0.05;   ///< samples stamped later than now + this are future-dated
  double slave_state_max_age_s = 0.1;  ///< anchor only on a slave JointState that arrived this recently
  /// A master sample may move each joint by at most velocity_max * dt * this (plus 1 mrad) since
  /// the last accepted one; a larger jump is rejected.
  double master_jump_factor = 1.5;
};

/// slave_station section.
struct SlaveStationConfig {
  double rate_hz = 100.0;            ///< control and JointState publish rate
  ik::SlaveIkParams ik;              ///< DLS by default
  double max_cycle_rate_hz = 1000.0;  ///< ceiling of the control rate: faster commands are coalesced
  double command_timeout_s = 0.25;   ///< no valid command for this long (monotonic): hold still
  double max_command_age_s = 0.25;   ///< commands whose master sample is older are stale
  double max_clock_skew_s = 0.05;    ///< commands stamped later than now + this are future-dated
  double max_resume_jump_m = 0.005;  ///< a target farther than this from the EE after a hold is refused
  double max_resume_angle_rad = 0.05;  ///< a target rotated more than this from the EE after a hold is refused
  double max_ee_speed_m_s = 0.25;      ///< commanded EE linear speed bound
  double max_ee_angular_speed_rad_s = 1.0;  ///< commanded EE angular speed bound
  double ee_burst_s = 0.1;             ///< the target may run ahead of the speed bounds by this much time
  double max_tracking_error_m = 0.05;  ///< target farther than this from the set-point EE: hold
  std::array<double, 3> workspace_min_m{0.2, -1.6, -0.8};  ///< target box, slave base frame
  std::array<double, 3> workspace_max_m{2.3, 1.6, 1.6};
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
/// The same from a parsed file; its file() is the path that relative file names resolve against.
DeploymentConfig readDeployment(const ConfigNode& root);

/// `relative` resolved against the directory of `file` (absolute paths are kept).
std::string resolvePath(const std::string& file, const std::string& relative);

}  // namespace teleop::config
