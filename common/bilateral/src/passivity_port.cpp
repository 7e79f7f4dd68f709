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

Eigen::Vector3d PassivityPort::limitPower(const Eigen::Vector3d& output, const Eigen::Vector3d& conjugate,
                                          double max_gain, double remote_energy_in, double dt) {
  last_gain_ = 0.0;
  if (!output.allFinite() || !conjugate.allFinite() || !finiteStep(remote_energy_in, dt)) return Eigen::Vector3d::Zero();
  Eigen::Vector3d out = output;
  const double power = output.dot(conjugate);
  const double excess = energy_out_ + std::max(0.0, power) * dt - remote_energy_in;
  const double conjugate_sq = conjugate.squaredNorm();
  if (params_.enabled && excess > 0.0 && conjugate_sq > 1e-12) {
    // The gain that removes exactly the excess this cycle: g |c|^2 dt = excess.
    last_gain_ = std::min(excess / (dt * conjugate_sq), max_gain);
    out -= last_gain_ * conjugate;
    dissipated_ += last_gain_ * conjugate_sq * dt;
  }
  book(out.dot(conjugate), remote_energy_in, dt);
  return out;
}

Eigen::Vector3d PassivityPort::passForce(const Eigen::Vector3d& force, const Eigen::Vector3d& velocity,
                                         double remote_energy_in, double dt) {
  // P = F . v = F . v_f with v_f the velocity along the force; the damper F' = F - alpha v_f acts
  // along the force only, so motion across it (along a wall) is not damped. No force: no power.
  const double force_norm = force.norm();
  const Eigen::Vector3d velocity_along =
      force_norm > 1e-12 ? Eigen::Vector3d(velocity.dot(force / force_norm) * (force / force_norm))
                         : Eigen::Vector3d::Zero();
  return limitPower(force, velocity_along, params_.max_damping, remote_energy_in, dt);
}

Eigen::Vector3d PassivityPort::passVelocity(const Eigen::Vector3d& velocity, const Eigen::Vector3d& contact_force,
                                            double remote_energy_in, double dt) {
  // P = -f_e . v = v . (-f_e); the admittance v' = v - beta (-f_e) = v + beta f_e.
  return limitPower(velocity, -contact_force, params_.max_admittance, remote_energy_in, dt);
}

}  // namespace teleop::bilateral
