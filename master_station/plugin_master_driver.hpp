#pragma once
#include <memory>
#include <string>

#include "master_driver.hpp"
#include "teleop/driver/driver_plugin.hpp"

namespace teleop::master {

/// The master arm through a driver plugin (docs/drivers.md): activated at construction, read
/// every cycle through the checked, timed DriverInstance; the operator's ENGAGE and each
/// published sample reach a scripted plugin (sim, replay) as events. A failed read (the arm's
/// fault, a stale or non-finite measurement, an overrun) leaves the plugin inactive: the station
/// publishes nothing more, so the mapper's master timeout holds the slave.
class PluginMasterDriver final : public MasterDriver {
 public:
  /// Throws driver::DriverError (naming the plugin) when it cannot be created, configured or
  /// activated, or its first read fails.
  PluginMasterDriver(std::shared_ptr<const driver::DriverPlugin> plugin, const driver::DriverSetup& setup);

  void start(std::int64_t now_ns) override;
  bool read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) override;
  bool finished() const override { return (state_.flags & TELEOP_DRIVER_STATE_FINISHED) != 0u; }
  void prepareNext() override;
  bool displaysForce() const override { return instance_.takesEffort(); }
  bool displayEffort(const kin::JointVector& tau, double dt) override;
  std::string faultText() const override { return instance_.errorText(); }

  const driver::DriverInstance& instance() const { return instance_; }

 private:
  driver::DriverInstance instance_;
  teleop_driver_state state_{};
};

}  // namespace teleop::master
