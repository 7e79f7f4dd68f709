#include "teleop/ik/weighted_task.hpp"

#include <stdexcept>
#include <string>

#include "teleop/kinematics/pose_error.hpp"

namespace teleop::ik {

WeightedTask::WeightedTask(const kin::ChainModel& model, double orientation_weight, const char* solver)
    : model_(model),
      joint_count_(model.jointCount()),
      q_min_(model.positionMin()),
      q_max_(model.positionMax()),
      data_(model_),
      jacobian_(kDim, model.jointCount()),
      jacobian_w_(kDim, model.jointCount()) {
  if (joint_count_ < kDim)
    throw std::invalid_argument(std::string(solver) + ": chain '" + model_.name() + "' has " +
                                std::to_string(joint_count_) + " joints; a full 6-D pose needs at least 6");
  const double w = orientation_weight;
  weight_ << 1.0, 1.0, 1.0, w, w, w;
  jacobian_w_.setZero();
  gram_.setZero();
}

double WeightedTask::error(const kin::Transform& base_T_target, const kin::JointVector& q, Vector6d& error_w) {
  kin::forwardKinematics(model_, q, data_);
  error_w = kin::poseError(base_T_target, data_.base_T_ee()).cwiseProduct(weight_);
  return error_w.norm();
}

void WeightedTask::formJacobian() {
  kin::jacobianBase(model_, data_, jacobian_);
  jacobian_w_ = weight_.asDiagonal() * jacobian_;
  gram_.noalias() = jacobian_w_ * jacobian_w_.transpose();
}

bool WeightedTask::clampToLimits(kin::JointVector& q) const {
  const bool outside = (q.array() < q_min_.array()).any() || (q.array() > q_max_.array()).any();
  q = q.cwiseMax(q_min_).cwiseMin(q_max_);
  return outside;
}

}  // namespace teleop::ik
