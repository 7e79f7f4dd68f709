#pragma once
#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// What the slave station needs from an arm: send joint position set-points and read back the
/// joints. A hardware driver implements this over the arm's controller; the station has already
/// checked every set-point (finite, within position, velocity and acceleration limits) before
/// command() sees it, and starts its set-point from what read() returns at start (the arm's real
/// pose, never the robot file's). Both calls run once per control cycle: no allocation, no
/// blocking I/O longer than a fraction of the cycle.
class SlaveDriver {
 public:
  virtual ~SlaveDriver() = default;
  /// Joint position set-point [rad] for the next cycle of length dt [s].
  virtual void command(const kin::JointVector& q_setpoint, double dt) = 0;
  /// Measured joint positions [rad] and velocities [rad/s].
  virtual void read(kin::JointVector& q, kin::JointVector& qdot) const = 0;
};

}  // namespace teleop::slave
