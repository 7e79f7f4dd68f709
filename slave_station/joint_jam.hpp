#pragma once
#include "sim_arm_settings.hpp"

namespace teleop::slave {

/// A simulated stuck valve: one joint of a simulated arm freezes where it is, a set time after
/// the arm first moved (its set-point left the start pose), and stays frozen. Test use only.
/// Real-time safe.
class JointJam {
 public:
  explicit JointJam(const SimArmSettings& settings)
      : joint_(settings.jam_joint), after_s_(settings.jam_after_s), q_start_(settings.q_start) {}

  /// Advances the arm's clock by dt [s] with the set-point just commanded; call before moving.
  void advance(const kin::JointVector& q_setpoint, double dt) {
    if (joint_ < 0) return;
    if (!moving_) moving_ = q_setpoint != q_start_;
    if (moving_ && dt > 0.0) moved_s_ += dt;
  }
  /// The joint (0-based) that no longer moves; -1 while none is frozen.
  int frozenJoint() const { return joint_ >= 0 && moving_ && moved_s_ >= after_s_ ? joint_ : -1; }

 private:
  int joint_;
  double after_s_;
  kin::JointVector q_start_;
  bool moving_ = false;
  double moved_s_ = 0.0;
};

}  // namespace teleop::slave
