#pragma once
#include <memory>
#include <optional>
#include <string>

#include "slave_driver.hpp"
#include "teleop/driver/driver_plugin.hpp"
#include "teleop/driver/driver_thread.hpp"

namespace teleop::slave {

/// The slave arm through a driver plugin (docs/drivers.md): activated at construction, its first
/// measurement read; each command() and read() goes through the plugin's checked, timed calls
/// (DriverInstance), in the station's loop or, with `thread` settings, on the driver's own
/// thread (DriverThread: command() hands the set-point over, read() takes the newest
/// measurement). A failed call leaves the plugin inactive: nothing more is written until
/// recover() (the operator's RESET) activates it again and it measures the arm.
class PluginSlaveDriver final : public SlaveDriver {
 public:
  /// Throws driver::DriverError (naming the plugin) when it cannot be created, configured or
  /// activated, or its first read fails.
  PluginSlaveDriver(std::shared_ptr<const driver::DriverPlugin> plugin, const driver::DriverSetup& setup,
                    const std::optional<driver::DriverThreadSettings>& thread = std::nullopt);

  bool command(const kin::JointVector& q_setpoint, double dt) override;
  bool read(kin::JointVector& q, kin::JointVector& qdot) override;
  /// The plugin's efforts (0 where its arm measures none).
  bool effort(kin::JointVector& tau) const override;
  bool recover() override;
  std::string faultText() const override;

  const driver::DriverPlugin& plugin() const { return instance_.plugin(); }
  /// The driver's own thread, if it runs on one (its warnings, its timing).
  const driver::DriverThread* thread() const { return thread_.get(); }

 private:
  driver::DriverInstance instance_;
  teleop_driver_state state_{};
  std::unique_ptr<driver::DriverThread> thread_;  ///< after instance_: stopped before it is destroyed
};

}  // namespace teleop::slave
