#include "teleop/bilateral/passivity_port.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace teleop::bilateral {
namespace {

bool finiteStep(double remote_energy_in, double dt) {
  return std::isfinite(remote_energy_in) && std::isfinite(dt) && dt > 0.0;
}

}  // namespace

PassivityPort::PassivityPort(const PassivityParams& params) : params_(params) {
  if (!(std::isfinite(params.max_damping) && params.max_damping >= 0.0))
    throw std::invalid_argument("max_damping: expected a finite damping >= 0 [N s/m]");
  if (!(std::isfinite(params.max_admittance) && params.max_admittance >= 0.0))
    throw std::invalid_argument("max_admittance: expected a finite admittance >= 0 [m/(N s)]");
}

void PassivityPort::book(double power, double remote_energy_in, double dt) {
  // The passivity observer: the sampled power split into what enters and what leaves here.
  if (power > 0.0)
    energy_out_ += power * dt;
  else
    energy_in_ -= power * dt;
  unremoved_ = std::max(unremoved_, energy_out_ - remote_energy_in);
}

Eigen::Vector3d PassivityPort::passForce(const Eigen::Vector3d& force, const Eigen::Vector3d& velocity,
                                         double remote_energy_in, double dt) {
  last_gain_ = 0.0;
  if (!force.allFinite() || !velocity.allFinite() || !finiteStep(remote_energy_in, dt)) return Eigen::Vector3d::Zero();
  Eigen::Vector3d out = force;
  const double power = force.dot(velocity);
  const double excess = energy_out_ + std::max(0.0, power) * dt - remote_energy_in;
  const double speed_sq = velocity.squaredNorm();
  if (params_.enabled && excess > 0.0 && speed_sq > 1e-12) {
    // The damper that removes exactly the excess this cycle: alpha |v|^2 dt = excess.
    last_gain_ = std::min(excess / (dt * speed_sq), params_.max_damping);
    out -= last_gain_ * velocity;
    dissipated_ += last_gain_ * speed_sq * dt;
  }
  book(out.dot(velocity), remote_energy_in, dt);
  return out;
}

Eigen::Vector3d PassivityPort::passVelocity(const Eigen::Vector3d& velocity, const Eigen::Vector3d& contact_force,
                                            double remote_energy_in, double dt) {
  last_gain_ = 0.0;
  if (!velocity.allFinite() || !contact_force.allFinite() || !finiteStep(remote_energy_in, dt))
    return Eigen::Vector3d::Zero();
  Eigen::Vector3d out = velocity;
  const double power = -contact_force.dot(velocity);
  const double excess = energy_out_ + std::max(0.0, power) * dt - remote_energy_in;
  const double force_sq = contact_force.squaredNorm();
  if (params_.enabled && excess > 0.0 && force_sq > 1e-12) {
    // The admittance that removes exactly the excess this cycle: beta |f_e|^2 dt = excess.
    last_gain_ = std::min(excess / (dt * force_sq), params_.max_admittance);
    out += last_gain_ * contact_force;
    dissipated_ += last_gain_ * force_sq * dt;
  }
  book(-contact_force.dot(out), remote_energy_in, dt);
  return out;
}

}  // namespace teleop::bilateral
