#include "plugin_slave_driver.hpp"

namespace teleop::slave {
namespace {
// A RESET waits this long for the driver thread to activate the plugin again (an arm behind a
// wire may take its connect timeout).
constexpr std::chrono::seconds kRecoverTimeout{5};
}  // namespace

PluginSlaveDriver::PluginSlaveDriver(std::shared_ptr<const driver::DriverPlugin> plugin,
                                     const driver::DriverSetup& setup,
                                     const std::optional<driver::DriverThreadSettings>& thread)
    : instance_(std::move(plugin), setup) {
  instance_.start(state_);
  if (thread) thread_ = std::make_unique<driver::DriverThread>(instance_, state_, *thread);
}

bool PluginSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  const auto count = static_cast<std::uint32_t>(q_setpoint.size());
  if (thread_) return thread_->write(q_setpoint.data(), count) == driver::DriverStatus::kOk;
  return instance_.write(q_setpoint.data(), count, dt) == driver::DriverStatus::kOk;
}

bool PluginSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) {
  const bool ok = (thread_ ? thread_->read(state_) : instance_.read(driver::wallClockNs(), state_)) ==
                  driver::DriverStatus::kOk;
  // The last good measurement on a failure (the station faults and holds it).
  for (Eigen::Index j = 0; j < q.size() && j < static_cast<Eigen::Index>(TELEOP_DRIVER_MAX_JOINTS); ++j) {
    q[j] = state_.position[j];
    qdot[j] = state_.velocity[j];
  }
  return ok;
}

bool PluginSlaveDriver::effort(kin::JointVector& tau) const {
  for (Eigen::Index j = 0; j < tau.size() && j < static_cast<Eigen::Index>(TELEOP_DRIVER_MAX_JOINTS); ++j)
    tau[j] = state_.effort[j];
  return true;
}

bool PluginSlaveDriver::recover() {
  if (thread_) return thread_->recover(kRecoverTimeout) && thread_->read(state_) == driver::DriverStatus::kOk;
  return instance_.activate() && instance_.read(driver::wallClockNs(), state_) == driver::DriverStatus::kOk;
}

std::string PluginSlaveDriver::faultText() const {
  return thread_ ? thread_->errorText() : instance_.errorText();
}

}  // namespace teleop::slave
