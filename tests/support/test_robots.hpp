#pragma once
// The shipped robot files, loaded once per test binary.
#include <string>

#include "teleop/config/robot_config.hpp"

namespace teleop::test {

inline const config::RobotConfig& titan() {
  static const config::RobotConfig robot =
      config::loadRobotConfig(std::string(TELEOP_SOURCE_DIR) + "/config/robots/titan.yaml");
  return robot;
}

inline const config::RobotConfig& wam() {
  static const config::RobotConfig robot =
      config::loadRobotConfig(std::string(TELEOP_SOURCE_DIR) + "/config/robots/wam.yaml");
  return robot;
}

}  // namespace teleop::test
