#include "teleop/bilateral/master_device.hpp"

#include <cmath>
#include <stdexcept>

namespace teleop::bilateral {

MasterDevice::MasterDevice(const MasterDeviceParams& params, const Eigen::Vector3d& start)
    : params_(params), x_(start) {
  const bool finite = std::isfinite(params.mass) && std::isfinite(params.damping) &&
                      std::isfinite(params.hand_stiffness) && std::isfinite(params.hand_damping);
  if (!finite || params.mass <= 0.0 || params.damping < 0.0 || params.hand_stiffness < 0.0 || params.hand_damping < 0.0)
    throw std::invalid_argument("master device: mass > 0, damping and the hand's stiffness and damping >= 0 expected");
  if (!start.allFinite()) throw std::invalid_argument("master device: a finite start position expected");
}

bool MasterDevice::step(const Eigen::Vector3d& x_ref, const Eigen::Vector3d& v_ref, const Eigen::Vector3d& reflected,
                        double dt) {
  if (!x_ref.allFinite() || !v_ref.allFinite() || !reflected.allFinite() || !std::isfinite(dt) || dt <= 0.0)
    return false;
  hand_ = params_.hand_stiffness * (x_ref - x_) + params_.hand_damping * (v_ref - v_);
  v_ += (hand_ + reflected - params_.damping * v_) / params_.mass * dt;  // velocity first: semi-implicit
  x_ += v_ * dt;
  return true;
}

}  // namespace teleop::bilateral
