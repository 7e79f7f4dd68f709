#include "plugin_slave_driver.hpp"

#include <chrono>

namespace teleop::slave {
namespace {
// The cycle's wall clock, for the plugin (a slave arm's plugin rarely needs it).
std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

PluginSlaveDriver::PluginSlaveDriver(std::shared_ptr<const driver::DriverPlugin> plugin,
                                     const driver::DriverSetup& setup)
    : instance_(std::move(plugin), setup) {
  const std::string who = "driver " + instance_.plugin().describe();
  if (!instance_.activate()) throw driver::DriverError(who + ": " + instance_.errorText());
  if (instance_.read(wallNs(), state_) != driver::DriverStatus::kOk)
    throw driver::DriverError(who + ": first read: " + instance_.errorText());
}

bool PluginSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  return instance_.write(q_setpoint.data(), static_cast<std::uint32_t>(q_setpoint.size()), dt) ==
         driver::DriverStatus::kOk;
}

bool PluginSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) {
  const bool ok = instance_.read(wallNs(), state_) == driver::DriverStatus::kOk;
  // The last good measurement on a failure (the station faults and holds it).
  for (Eigen::Index j = 0; j < q.size() && j < static_cast<Eigen::Index>(TELEOP_DRIVER_MAX_JOINTS); ++j) {
    q[j] = state_.position[j];
    qdot[j] = state_.velocity[j];
  }
  return ok;
}

bool PluginSlaveDriver::recover() {
  return instance_.activate() && instance_.read(wallNs(), state_) == driver::DriverStatus::kOk;
}

std::string PluginSlaveDriver::faultText() const { return instance_.errorText(); }

}  // namespace teleop::slave
