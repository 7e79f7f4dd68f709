#pragma once
#include <memory>
#include <string>

#include "plugin_master_driver.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop::master {

/// What the master's built-in scripted drivers need besides the deployment (the command line's
/// --scenario and --log-dir).
struct MasterRun {
  std::string scenario_file;  ///< sim: the scenario (trajectory, constraint)
  std::string log_dir;        ///< sim: write master_desired.csv here at the end ("" none)
};

/// The driver plugin master_station.driver names, loaded, created, configured and activated
/// (docs/drivers.md): "sim" (teleop_master_sim: the seed's autonomous mode through the
/// constrained WAM IK) and "replay" (teleop_master_replay: a recorded CSV) are built-in plugins;
/// "plugin" loads driver_plugin with driver_params. Throws std::invalid_argument for a sim
/// without a scenario, driver::DriverError for a plugin that cannot be loaded or set up.
std::unique_ptr<PluginMasterDriver> makeMasterDriver(const config::MasterStationConfig& config,
                                                     const config::RobotConfig& robot, const MasterRun& run);

}  // namespace teleop::master
