#include "slave_drivers.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "plugin_slave_driver.hpp"
#include "sim_arm_settings.hpp"
#include "sim_contact_text.hpp"
#include "teleop/station/driver_setup.hpp"

namespace teleop::slave {
namespace {

// How the simulated arm starts and fails (test keys of the slave_station section), checked
// against the robot: a start pose of the wrong size or outside the limits is a set-up error.
SimArmSettings simulatedArm(const config::SlaveStationConfig& config, const config::RobotConfig& robot) {
  const kin::ChainModel& model = robot.model;
  SimArmSettings arm{robot.initial_q};
  if (!config.sim_start_q.empty()) {
    if (static_cast<int>(config.sim_start_q.size()) != model.jointCount()) {
      throw std::runtime_error("slave_station.sim_start_deg has " +
                               std::to_string(config.sim_start_q.size()) + " values for the " +
                               std::to_string(model.jointCount()) + " joints of robot '" + model.name() +
                               "'");
    }
    for (int j = 0; j < model.jointCount(); ++j) {
      arm.q_start[j] = config.sim_start_q[static_cast<std::size_t>(j)];
      if (!model.limits(j).contains(arm.q_start[j])) {
        throw std::runtime_error("slave_station.sim_start_deg: joint " +
                                 robot.joint_names[static_cast<std::size_t>(j)] +
                                 " starts outside its limits (" + robot.source_path + ")");
      }
    }
  }
  if (config.sim_jam_joint > model.jointCount()) {
    throw std::runtime_error("slave_station.sim_jam_joint " + std::to_string(config.sim_jam_joint) +
                             ": robot '" + model.name() + "' has " + std::to_string(model.jointCount()) +
                             " joints");
  }
  arm.jam_joint = config.sim_jam_joint - 1;
  arm.jam_after_s = config.sim_jam_after_s;
  return arm;
}

std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// The built-in simulations' params (slave_station/plugins/simulated_arm_plugin.hpp), from the
// deployment's sim_* and time_constant_s keys, checked above against the robot.
std::vector<std::pair<std::string, std::string>> simulatedArmParams(const config::SlaveStationConfig& config,
                                                                    const config::RobotConfig& robot,
                                                                    const SimArmSettings& arm) {
  std::string start;
  for (Eigen::Index j = 0; j < arm.q_start.size(); ++j) start += (j ? "," : "") + numberText(arm.q_start[j]);
  std::vector<std::pair<std::string, std::string>> params = {{"start_rad", start},
                                                             {"jam_joint", std::to_string(arm.jam_joint + 1)},
                                                             {"jam_after_s", numberText(arm.jam_after_s)}};
  if (config.driver == "sim") params.emplace_back("time_constant_s", numberText(config.time_constant_s));
  if (!config.sim_contact.empty()) {
    params.emplace_back("robot_file", robot.source_path);
    params.emplace_back("contact", contactText(config.sim_contact));
  }
  return params;
}

}  // namespace

std::string slaveDriverPlugin(const config::SlaveStationConfig& config) {
  if (config.driver == "plugin") return config.driver_plugin;
  return "teleop_slave_" + config.driver;  // the built-in ones: teleop_slave_sim, teleop_slave_kinematic
}

std::unique_ptr<PluginSlaveDriver> makeSlaveDriver(const config::SlaveStationConfig& config,
                                                   const config::RobotConfig& robot) {
  // On its own thread the driver's cycle is the thread's (its slow-call count is against it).
  driver::DriverSetup setup =
      station::driverSetupOf(robot, config.driver_thread ? config.driver_thread->rate_hz : config.rate_hz,
                             config.driver_max_age, config.driver_max_call);
  if (config.driver == "plugin") {
    setup.params = config.driver_params;
  } else {
    setup.params = simulatedArmParams(config, robot, simulatedArm(config, robot));
  }
  return std::make_unique<PluginSlaveDriver>(
      driver::DriverPlugin::load(slaveDriverPlugin(config), driver::driverSearchPath()), setup,
      config.driver_thread);
}

}  // namespace teleop::slave
