#pragma once
#include <Eigen/Core>

namespace teleop::bilateral {

/// Bounds on the force sent to the operator's master device (docs/bilateral.md, "Safety").
struct ForceLimits {
  double max_force = 15.0;  ///< [N] largest force norm at the operator's hand. ASSUMPTION: a desktop haptic arm
  /// [N/s] largest change of the force per second. ASSUMPTION: 15 N in 5 ms; a slower bound acts as
  /// a lag in the force loop and makes a stiff contact oscillate even without delay (docs/bilateral.md).
  double max_rate = 3000.0;
};

/// Clamps the reflected force to ForceLimits: its norm to max_force, its change from the last
/// output to max_rate dt. zero() sets the output to zero at once (e-stop, disengage, a lost or
/// stale force stream): the next forces rise from zero at the rate bound, so a force stream that
/// comes back does not kick the operator's hand. Real-time safe; never NaN.
class ForceLimiter {
 public:
  /// Throws std::invalid_argument unless both limits are finite and > 0. Set-up only.
  explicit ForceLimiter(const ForceLimits& limits);

  /// One cycle of dt [s]: the force to send for the desired one. A non-finite desired force or
  /// dt is refused: the output goes to zero (as zero()) and refusedCount() counts it.
  Eigen::Vector3d limit(const Eigen::Vector3d& desired, double dt);
  void zero() { last_.setZero(); }
  const Eigen::Vector3d& last() const { return last_; }
  long refusedCount() const { return refused_; }
  const ForceLimits& limits() const { return limits_; }

 private:
  ForceLimits limits_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  long refused_ = 0;
};

}  // namespace teleop::bilateral
