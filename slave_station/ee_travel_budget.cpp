#include "ee_travel_budget.hpp"

#include <algorithm>

#include "teleop/time/duration.hpp"

namespace teleop::slave {

EeTravelBudget::EeTravelBudget(double linear_speed_m_s, double angular_speed_rad_s, double burst_s)
    : linear_speed_(linear_speed_m_s),
      angular_speed_(angular_speed_rad_s),
      linear_cap_m_(linear_speed_m_s * burst_s),
      angular_cap_rad_(angular_speed_rad_s * burst_s),
      linear_m_(linear_cap_m_),
      angular_rad_(angular_cap_rad_) {}

void EeTravelBudget::refill(std::int64_t now_mono_ns) {
  if (refilled_once_ && now_mono_ns > refilled_mono_ns_) {
    const double elapsed_s = time::secondsBetween(refilled_mono_ns_, now_mono_ns);
    linear_m_ = std::min(linear_cap_m_, linear_m_ + linear_speed_ * elapsed_s);
    angular_rad_ = std::min(angular_cap_rad_, angular_rad_ + angular_speed_ * elapsed_s);
  }
  if (!refilled_once_ || now_mono_ns > refilled_mono_ns_) refilled_mono_ns_ = now_mono_ns;
  refilled_once_ = true;
}

}  // namespace teleop::slave
