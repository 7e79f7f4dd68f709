#include "teleop/ik/joint_limit_constraint.hpp"

#include <stdexcept>
#include <string>

namespace teleop::ik {

JointLimitConstraint::JointLimitConstraint(const kin::ChainModel& model,
                                           const JointLimitConstraintParams& params)
    : params_(params), joint_count_(model.jointCount()) {
  params_.validate();
  if (params_.joint_index >= joint_count_)
    throw std::invalid_argument("master IK params: 'joint_limit.joint_index' " +
                                std::to_string(params_.joint_index) + " is not a joint of '" +
                                model.name() + "' (" + std::to_string(joint_count_) + " joints)");
}

void JointLimitConstraint::evaluate(const kin::JointVector& q, ConstraintRow& out) const {
  const double q_i = q[params_.joint_index];
  const bool lower = params_.side == JointLimitSide::kLower;
  // eq 4.22: distance of q_i from the guarded limit.
  out.distance = lower ? q_i - params_.limit : params_.limit - q_i;
  out.error = params_.threshold - out.distance;  // e_q = d_hat_q - d_q
  out.margin = out.distance - params_.threshold;
  out.margin_sign = 1.0;
  out.dls_scale = 1.0;
  // eq 4.24: +u_i^T avoids q_min, -u_i^T avoids q_max, so row . q_dot = d_dot_q.
  out.row.setZero(joint_count_);
  out.row[params_.joint_index] = lower ? 1.0 : -1.0;
}

}  // namespace teleop::ik
