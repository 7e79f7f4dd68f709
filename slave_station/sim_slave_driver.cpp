#include "sim_slave_driver.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::slave {

SimSlaveDriver::SimSlaveDriver(const kin::JointVector& velocity_max, const SimArmSettings& arm,
                               double time_constant_s)
    : velocity_max_(velocity_max),
      q_(arm.q_start),
      qdot_(kin::JointVector::Zero(arm.q_start.size())),
      time_constant_s_(time_constant_s),
      jam_(arm) {}

bool SimSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  // Exact discretisation of q_dot = (q_set - q) / tau over dt, then the rate limit.
  if (!(dt > 0.0)) {
    qdot_.setZero();  // no time passed (the first cycle): the arm has not moved
    return true;
  }
  jam_.advance(q_setpoint, dt);
  const int frozen = jam_.frozenJoint();
  const double blend = time_constant_s_ > 0.0 ? 1.0 - std::exp(-dt / time_constant_s_) : 1.0;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    if (j == frozen) {
      qdot_[j] = 0.0;  // the stuck valve: the joint stays where it froze
      continue;
    }
    double step = blend * (q_setpoint[j] - q_[j]);
    const double max_step = velocity_max_[j] * dt;
    step = std::clamp(step, -max_step, max_step);
    q_[j] += step;
    qdot_[j] = step / dt;
  }
  return true;
}

bool SimSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) {
  q = q_;
  qdot = qdot_;
  return true;
}

}  // namespace teleop::slave
