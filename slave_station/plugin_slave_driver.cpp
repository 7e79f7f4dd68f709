#include "plugin_slave_driver.hpp"

namespace teleop::slave {

PluginSlaveDriver::PluginSlaveDriver(std::shared_ptr<const driver::DriverPlugin> plugin,
                                     const driver::DriverSetup& setup)
    : instance_(std::move(plugin), setup) {
  instance_.start(state_);
}

bool PluginSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  return instance_.write(q_setpoint.data(), static_cast<std::uint32_t>(q_setpoint.size()), dt) ==
         driver::DriverStatus::kOk;
}

bool PluginSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) {
  const bool ok = instance_.read(driver::wallClockNs(), state_) == driver::DriverStatus::kOk;
  // The last good measurement on a failure (the station faults and holds it).
  for (Eigen::Index j = 0; j < q.size() && j < static_cast<Eigen::Index>(TELEOP_DRIVER_MAX_JOINTS); ++j) {
    q[j] = state_.position[j];
    qdot[j] = state_.velocity[j];
  }
  return ok;
}

bool PluginSlaveDriver::recover() {
  return instance_.activate() && instance_.read(driver::wallClockNs(), state_) == driver::DriverStatus::kOk;
}

std::string PluginSlaveDriver::faultText() const { return instance_.errorText(); }

}  // namespace teleop::slave
