#include "master_drivers.hpp"

#include <cstdio>
#include <stdexcept>

#include "teleop/station/driver_setup.hpp"

namespace teleop::master {

std::unique_ptr<PluginMasterDriver> makeMasterDriver(const config::MasterStationConfig& config,
                                                     const config::RobotConfig& robot, const MasterRun& run) {
  driver::DriverSetup setup =
      station::driverSetupOf(robot, config.rate_hz, config.driver_max_age, config.driver_max_call);
  std::string plugin;
  if (config.driver == "sim") {
    if (run.scenario_file.empty()) throw std::invalid_argument("the sim driver needs --scenario FILE");
    plugin = "teleop_master_sim";
    setup.params = {{"robot_file", robot.source_path},
                    {"constraints_file", config.constraints_file},
                    {"scenario", run.scenario_file}};
    if (!run.log_dir.empty()) setup.params.emplace_back("log_dir", run.log_dir);
    // Force feedback: the sim's EE is a device held by a modelled hand, which the force pushes.
    if (config.force_feedback.enabled) {
      const bilateral::MasterDeviceParams device = config.force_feedback.device();
      char text[128];
      std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g", device.mass, device.damping,
                    device.hand_stiffness, device.hand_damping);
      setup.params.emplace_back("device", text);
    }
  } else if (config.driver == "replay") {
    plugin = "teleop_master_replay";
    setup.params = {{"robot_file", robot.source_path}, {"replay_file", config.replay_file}};
  } else {
    plugin = config.driver_plugin;
    setup.params = config.driver_params;
  }
  return std::make_unique<PluginMasterDriver>(driver::DriverPlugin::load(plugin, driver::driverSearchPath()),
                                              setup);
}

}  // namespace teleop::master
