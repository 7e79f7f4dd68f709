#pragma once
#include <cstdint>

namespace teleop::slave {

/// The EE speed bounds as token buckets of travel: the commanded target may move by as much
/// distance [m] and angle [rad] as the buckets hold; they refill at the speed bounds with
/// monotonic time only, up to one burst (speed x burst time). Nothing else refills them: not a
/// hold, not a resume, not an engage. So over any window W the target travels at most
/// speed x W + speed x burst, however its steps and resumes are arranged. Real-time safe.
class EeTravelBudget {
 public:
  /// Full at start. Speeds [m/s], [rad/s]; burst [s].
  EeTravelBudget(double linear_speed_m_s, double angular_speed_rad_s, double burst_s);

  /// Adds what the time since the last refill earned (nothing for a clock that went back).
  void refill(std::int64_t now_mono_ns);
  bool allows(double distance_m, double angle_rad) const {
    return distance_m <= linear_m_ && angle_rad <= angular_rad_;
  }
  void charge(double distance_m, double angle_rad) {
    linear_m_ -= distance_m;
    angular_rad_ -= angle_rad;
  }
  double linearLeft() const { return linear_m_; }

 private:
  double linear_speed_, angular_speed_;
  double linear_cap_m_, angular_cap_rad_;
  double linear_m_, angular_rad_;
  std::int64_t refilled_mono_ns_ = 0;
  bool refilled_once_ = false;
};

}  // namespace teleop::slave
