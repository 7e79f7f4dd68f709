#pragma once
// The test driver plugin faulty_arm (tests/support/driver_plugins), loaded from the build's test
// driver folder, and the two-joint arm its tests create it for.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "teleop/driver/driver_plugin.hpp"

namespace teleop::test {

inline std::shared_ptr<const driver::DriverPlugin> faultyArm() {
  return driver::DriverPlugin::load("teleop_test_faulty_arm", {TELEOP_TEST_DRIVER_DIR});
}

/// Joints j1 and j2 at (0.1, -0.2), limits of +-1 rad and 1 rad/s, a cycle of cycle_s, `params`
/// for the plugin; the call time limits stay the defaults.
inline driver::DriverSetup twoJointArm(double cycle_s,
                                       std::vector<std::pair<std::string, std::string>> params = {}) {
  driver::DriverSetup setup;
  setup.joint_names = {"j1", "j2"};
  setup.initial_position = {0.1, -0.2};
  setup.position_min = {-1, -1};
  setup.position_max = {1, 1};
  setup.velocity_max = {1, 1};
  setup.cycle_s = cycle_s;
  setup.params = std::move(params);
  return setup;
}

}  // namespace teleop::test
