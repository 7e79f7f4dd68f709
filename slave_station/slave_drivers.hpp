#pragma once
#include <memory>

#include "plugin_slave_driver.hpp"
#include "teleop/driver/driver_plugin.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop::slave {

/// The driver plugin slave_station.driver names, loaded, created, configured and activated
/// (docs/drivers.md): "sim" (teleop_slave_sim: the hydraulic-like lagged arm) and "kinematic"
/// (teleop_slave_kinematic: the seed's kinematic simulation) are built-in plugins, started as the
/// test keys sim_start_deg / sim_jam_joint say; "plugin" loads driver_plugin with driver_params.
/// Throws std::runtime_error with the key for a start pose or jam joint the robot cannot have,
/// and driver::DriverError for a plugin that cannot be loaded or set up.
std::unique_ptr<PluginSlaveDriver> makeSlaveDriver(const config::SlaveStationConfig& config,
                                                   const config::RobotConfig& robot);

/// The plugin name or path the deployment's driver means.
std::string slaveDriverPlugin(const config::SlaveStationConfig& config);

}  // namespace teleop::slave
