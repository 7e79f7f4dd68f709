#pragma once
#include <chrono>

#include "teleop/config/robot_config.hpp"
#include "teleop/driver/driver_plugin.hpp"

namespace teleop::station {

/// The arm as a driver plugin sees it (the robot file: joint names, initial pose, position and
/// velocity limits), the station's control period and its driver bounds; no params yet.
driver::DriverSetup driverSetupOf(const config::RobotConfig& robot, double rate_hz, std::chrono::nanoseconds max_age,
                                  std::chrono::nanoseconds max_call);

}  // namespace teleop::station
