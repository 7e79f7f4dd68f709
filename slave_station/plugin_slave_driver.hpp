#pragma once
#include <memory>
#include <string>

#include "slave_driver.hpp"
#include "teleop/driver/driver_plugin.hpp"

namespace teleop::slave {

/// The slave arm through a driver plugin (docs/drivers.md): activated at construction, its first
/// measurement read; each command() and read() goes through the plugin's checked, timed calls
/// (DriverInstance). A failed call leaves the plugin inactive: nothing more is written until
/// recover() (the operator's RESET) activates it again and it measures the arm.
class PluginSlaveDriver final : public SlaveDriver {
 public:
  /// Throws driver::DriverError (naming the plugin) when it cannot be created, configured or
  /// activated, or its first read fails.
  PluginSlaveDriver(std::shared_ptr<const driver::DriverPlugin> plugin, const driver::DriverSetup& setup);

  bool command(const kin::JointVector& q_setpoint, double dt) override;
  bool read(kin::JointVector& q, kin::JointVector& qdot) override;
  bool recover() override;
  std::string faultText() const override;

  const driver::DriverInstance& instance() const { return instance_; }

 private:
  driver::DriverInstance instance_;
  teleop_driver_state state_{};
};

}  // namespace teleop::slave
