#pragma once
#include <cstdint>
#include <string>

#include "teleop/kinematics/types.hpp"

namespace teleop::master {

/// Source of the master arm's joints. The station calls read() once per cycle and publishes what
/// it returns. A hardware driver for a real WAM reads the arm's encoders here (and ignores
/// start()); autonomous drivers (sim, replay) begin their motion at start(). read() must not
/// allocate or block for longer than a fraction of the cycle.
class MasterDriver {
 public:
  virtual ~MasterDriver() = default;
  /// The operator engaged at now_ns [ns, wall clock].
  virtual void start(std::int64_t now_ns) = 0;
  /// Joint positions [rad] and velocities [rad/s] for this cycle; false if unavailable.
  virtual bool read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) = 0;
  /// True once an autonomous driver has played all it has (hardware: never).
  virtual bool finished() const = 0;
  /// Called once the cycle's sample is published. An autonomous driver may compute its next
  /// sample here, so that its own work is not between a sample's time stamp and its publication
  /// (a hardware driver's read() is an encoder read of a few microseconds). Default: nothing.
  virtual void prepareNext() {}
  /// True for a device that can push on the operator's hand (force feedback): displayEffort()
  /// works. Default: a read-only arm.
  virtual bool displaysForce() const { return false; }
  /// The joint torques [N m] to display this cycle (J^T f of the reflected force; zero when no
  /// force may reach the operator), dt [s] since the previous one. False when the driver failed
  /// (faultText() says why). Real-time safe.
  virtual bool displayEffort(const kin::JointVector& tau, double dt) {
    (void)tau;
    (void)dt;
    return false;
  }
  /// Why the last read() returned false because the driver failed ("" if it did not).
  virtual std::string faultText() const { return {}; }
};

}  // namespace teleop::master
