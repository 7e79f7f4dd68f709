#include "slave_drivers.hpp"

#include <stdexcept>
#include <string>

#include "kinematic_slave_driver.hpp"
#include "sim_slave_driver.hpp"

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

}  // namespace

std::unique_ptr<SlaveDriver> makeSlaveDriver(const config::SlaveStationConfig& config,
                                             const config::RobotConfig& robot) {
  const SimArmSettings arm = simulatedArm(config, robot);
  if (config.driver == "kinematic") return std::make_unique<KinematicSlaveDriver>(arm);
  return std::make_unique<SimSlaveDriver>(robot.model, arm, config.time_constant_s);
}

}  // namespace teleop::slave
