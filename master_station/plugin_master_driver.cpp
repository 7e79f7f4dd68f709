#include "plugin_master_driver.hpp"

namespace teleop::master {

PluginMasterDriver::PluginMasterDriver(std::shared_ptr<const driver::DriverPlugin> plugin,
                                       const driver::DriverSetup& setup)
    : instance_(std::move(plugin), setup) {
  instance_.start(state_);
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

bool PluginMasterDriver::displayEffort(const kin::JointVector& tau, double dt) {
  return instance_.writeEffort(tau.data(), static_cast<std::uint32_t>(tau.size()), dt) ==
         driver::DriverStatus::kOk;
}

void PluginMasterDriver::prepareNext() { instance_.notify(TELEOP_DRIVER_EVENT_PUBLISHED, 0); }

}  // namespace teleop::master
