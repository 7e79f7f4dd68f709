#include "divergence_monitor.hpp"

#include <cmath>

namespace teleop::slave {

bool DivergenceMonitor::beyondForTooLong(const kin::JointVector& q_measured,
                                         const kin::JointVector& q_setpoint, std::int64_t now_mono_ns) {
  worst_rad_ = 0.0;
  worst_joint_ = 0;
  for (Eigen::Index j = 0; j < q_measured.size(); ++j) {
    const double divergence = std::abs(q_measured[j] - q_setpoint[j]);
    if (divergence > worst_rad_) {
      worst_rad_ = divergence;
      worst_joint_ = static_cast<int>(j);
    }
  }
  if (!(worst_rad_ > bound_rad_)) {
    beyond_since_ns_ = -1;
    return false;
  }
  if (beyond_since_ns_ < 0) beyond_since_ns_ = now_mono_ns;
  return now_mono_ns - beyond_since_ns_ >= time_ns_;
}

}  // namespace teleop::slave
