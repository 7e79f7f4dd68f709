#include "plugin_master_driver.hpp"

#include <chrono>

namespace teleop::master {
namespace {
std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

PluginMasterDriver::PluginMasterDriver(std::shared_ptr<const driver::DriverPlugin> plugin,
                                       const driver::DriverSetup& setup)
    : instance_(std::move(plugin), setup) {
  const std::string who = "driver " + instance_.plugin().describe();
  if (!instance_.activate()) throw driver::DriverError(who + ": " + instance_.errorText());
  if (instance_.read(wallNs(), state_) != driver::DriverStatus::kOk)
    throw driver::DriverError(who + ": first read: " + instance_.errorText());
}

void PluginMasterDriver::start(std::int64_t now_ns) { instance_.notify(TELEOP_DRIVER_EVENT_ENGAGE, now_ns); }

bool PluginMasterDriver::read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) {
  if (instance_.read(now_ns, state_) != driver::DriverStatus::kOk) return false;
  for (Eigen::Index j = 0; j < q.size() && j < static_cast<Eigen::Index>(TELEOP_DRIVER_MAX_JOINTS); ++j) {
    q[j] = state_.position[j];
    qdot[j] = state_.velocity[j];
  }
  return true;
}

void PluginMasterDriver::prepareNext() { instance_.notify(TELEOP_DRIVER_EVENT_PUBLISHED, 0); }

}  // namespace teleop::master
