#pragma once
#include <chrono>
#include <cstdint>

#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// Watches the measured joints against the set-point they were commanded: a joint farther than a
/// bound for longer than a time means the arm is not where the station drives it (a stuck valve,
/// an arm displaced or sagging, a driver that lost its arm). Real-time safe.
class DivergenceMonitor {
 public:
  DivergenceMonitor(double bound_rad, std::chrono::nanoseconds time)
      : bound_rad_(bound_rad), time_ns_(time.count()) {}

  /// Forgets a divergence in progress (the set-point was just taken from the measured joints).
  void clear() { beyond_since_ns_ = -1; }
  /// True when some joint of q_measured has been farther than the bound from q_setpoint at every
  /// check for at least the time, up to now_mono_ns. Both vectors finite, of one size.
  bool beyondForTooLong(const kin::JointVector& q_measured, const kin::JointVector& q_setpoint,
                        std::int64_t now_mono_ns);

  /// The joint (0-based) farthest from its set-point at the last check, and by how much [rad].
  int worstJoint() const { return worst_joint_; }
  double worstDivergence() const { return worst_rad_; }

 private:
  double bound_rad_;
  std::int64_t time_ns_;
  std::int64_t beyond_since_ns_ = -1;
  int worst_joint_ = 0;
  double worst_rad_ = 0.0;
};

}  // namespace teleop::slave
