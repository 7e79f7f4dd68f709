#pragma once
#include <string>

#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// What the slave station needs from an arm: send joint position set-points and read back the
/// joints. The station runs every arm through a driver plugin (PluginSlaveDriver,
/// docs/drivers.md); the simulated arms implement this directly too, for unit tests and for the
/// built-in plugins. The station has already checked every set-point (finite, within position,
/// velocity and acceleration limits) before command() sees it, and starts its set-point from
/// what read() returns at start (the arm's real pose, never the robot file's). Both calls run
/// once per control cycle: no allocation, no blocking I/O longer than a fraction of the cycle.
class SlaveDriver {
 public:
  virtual ~SlaveDriver() = default;
  /// Joint position set-point [rad] for the next cycle of length dt [s]; false when the driver
  /// failed (faultText() says why): the station faults and writes nothing more.
  virtual bool command(const kin::JointVector& q_setpoint, double dt) = 0;
  /// Measured joint positions [rad] and velocities [rad/s]; false when there is no usable
  /// measurement (the arm's fault, a stale or non-finite one): the station faults.
  virtual bool read(kin::JointVector& q, kin::JointVector& qdot) = 0;
  /// The joint efforts [N m] of the last read() (the arm's torque sensors, or what a simulation's
  /// walls cause); false when the arm measures none. Real-time safe.
  virtual bool effort(kin::JointVector& tau) const {
    (void)tau;
    return false;
  }
  /// After a fault, at the operator's RESET: true once the driver works again (read() then gives
  /// the arm's pose, where the set-point starts again).
  virtual bool recover() { return true; }
  /// Why the last command() or read() failed ("" if none did).
  virtual std::string faultText() const { return {}; }
};

}  // namespace teleop::slave
