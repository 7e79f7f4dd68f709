#include "kinematic_slave_driver.hpp"

namespace teleop::slave {

KinematicSlaveDriver::KinematicSlaveDriver(const kin::JointVector& q0)
    : q_(q0), qdot_(kin::JointVector::Zero(q0.size())) {}

void KinematicSlaveDriver::command(const kin::JointVector& q_setpoint, double dt) {
  if (dt > 0.0) qdot_ = (q_setpoint - q_) / dt;
  q_ = q_setpoint;
}

void KinematicSlaveDriver::read(kin::JointVector& q, kin::JointVector& qdot) const {
  q = q_;
  qdot = qdot_;
}

}  // namespace teleop::slave
