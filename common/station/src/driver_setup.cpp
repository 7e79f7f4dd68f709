#include "teleop/station/driver_setup.hpp"

namespace teleop::station {

driver::DriverSetup driverSetupOf(const config::RobotConfig& robot, double rate_hz, std::chrono::nanoseconds max_age,
                                  std::chrono::nanoseconds max_call) {
  driver::DriverSetup setup;
  const kin::ChainModel& model = robot.model;
  setup.joint_names = robot.joint_names;
  for (int j = 0; j < model.jointCount(); ++j) {
    setup.initial_position.push_back(robot.initial_q[j]);
    setup.position_min.push_back(model.limits(j).position_min);
    setup.position_max.push_back(model.limits(j).position_max);
    setup.velocity_max.push_back(model.limits(j).velocity_max);
  }
  setup.cycle_s = 1.0 / rate_hz;
  setup.max_measurement_age = max_age;
  setup.max_call_time = max_call;
  return setup;
}

}  // namespace teleop::station
