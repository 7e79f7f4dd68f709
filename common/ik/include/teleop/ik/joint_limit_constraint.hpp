#pragma once
#include "teleop/ik/master_constraint.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::ik {

/// Joint-limit avoidance of one joint (section 4.3.2):
///   d_q = q_i - q_i,min (lower side) or q_i,max - q_i (upper side)    (eq 4.22)
///   e_q = d_hat_q - d_q,   row = +-u_i^T (+ for the lower limit)        (eqs 4.22-4.24)
/// so that row . q_dot = d_dot_q and the transpose law pushes d_q back up to d_hat_q.
class JointLimitConstraint {
 public:
  /// Throws std::invalid_argument if params are invalid or joint_index is not a joint of model.
  JointLimitConstraint(const kin::ChainModel& model, const JointLimitConstraintParams& params);

  /// Evaluates the row at q (q.size() == the model's joint count). Real-time safe.
  void evaluate(const kin::JointVector& q, ConstraintRow& out) const;

  const JointLimitConstraintParams& params() const { return params_; }

 private:
  JointLimitConstraintParams params_;
  int joint_count_ = 0;
};

}  // namespace teleop::ik
