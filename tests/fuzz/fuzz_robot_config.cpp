// libFuzzer harness: a robot file (config/robots/*.yaml) through readRobotConfig, the code behind
// loadRobotConfig. Accepted robots must hold only finite numbers.
#include "config_fuzz_support.hpp"
#include "teleop/config/robot_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::fuzz::runConfigLoader(data, size, "robot.yaml", [](const teleop::config::ConfigNode& root) {
    const teleop::config::RobotConfig robot = teleop::config::readRobotConfig(root);
    for (int i = 0; i < robot.model.rowCount(); ++i) {
      const teleop::kin::DhRow& row = robot.model.row(i);
      teleop::fuzz::requireFinite(row.a + row.alpha + row.d + row.theta_offset, "D-H parameter");
    }
    for (int j = 0; j < robot.model.jointCount(); ++j) {
      const teleop::kin::JointLimits& limits = robot.model.limits(j);
      teleop::fuzz::requireFinite(limits.position_min + limits.position_max + limits.velocity_max, "joint limit");
      teleop::fuzz::requireFinite(robot.initial_q[j], "initial position");
    }
  });
  return 0;
}
