#pragma once
#include <memory>

#include "slave_driver.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop::slave {

/// The driver slave_station.driver names ("sim": the hydraulic-like lagged arm; "kinematic": the
/// seed's kinematic simulation), started as the test keys sim_start_deg / sim_jam_joint say.
/// Throws std::runtime_error with the key for a start pose or jam joint the robot cannot have.
std::unique_ptr<SlaveDriver> makeSlaveDriver(const config::SlaveStationConfig& config,
                                             const config::RobotConfig& robot);

}  // namespace teleop::slave
