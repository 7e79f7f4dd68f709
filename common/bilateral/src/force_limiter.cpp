#include "teleop/bilateral/force_limiter.hpp"

#include <cmath>
#include <stdexcept>

namespace teleop::bilateral {

ForceLimiter::ForceLimiter(const ForceLimits& limits) : limits_(limits) {
  if (!(std::isfinite(limits.max_force) && limits.max_force > 0.0))
    throw std::invalid_argument("max_force: expected a finite force > 0 [N]");
  if (!(std::isfinite(limits.max_rate) && limits.max_rate > 0.0))
    throw std::invalid_argument("max_rate: expected a finite rate > 0 [N/s]");
}

Eigen::Vector3d ForceLimiter::limit(const Eigen::Vector3d& desired, double dt) {
  if (!desired.allFinite() || !std::isfinite(dt) || dt <= 0.0) {
    ++refused_;
    zero();
    return last_;
  }
  Eigen::Vector3d target = desired;
  const double norm = target.norm();
  if (norm > limits_.max_force) target *= limits_.max_force / norm;
  Eigen::Vector3d step = target - last_;
  const double max_step = limits_.max_rate * dt;
  const double step_norm = step.norm();
  if (step_norm > max_step) step *= max_step / step_norm;
  last_ += step;
  return last_;
}

}  // namespace teleop::bilateral
