#include "kinematic_slave_driver.hpp"

namespace teleop::slave {

KinematicSlaveDriver::KinematicSlaveDriver(const SimArmSettings& arm)
    : q_(arm.q_start), qdot_(kin::JointVector::Zero(arm.q_start.size())), jam_(arm) {}

bool KinematicSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  jam_.advance(q_setpoint, dt);
  const int frozen = jam_.frozenJoint();
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double q = j == frozen ? q_[j] : q_setpoint[j];
    if (dt > 0.0) qdot_[j] = (q - q_[j]) / dt;
    q_[j] = q;
  }
  return true;
}

bool KinematicSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) {
  q = q_;
  qdot = qdot_;
  return true;
}

}  // namespace teleop::slave
