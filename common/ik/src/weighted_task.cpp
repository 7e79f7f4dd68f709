#include "teleop/ik/weighted_task.hpp"

#include <stdexcept>
#include <string>


namespace teleop::ik {

WeightedTask::WeightedTask(const kin::ChainModel& model, double orientation_weight, const char* solver)
    : model_(model),
      joint_count_(model.jointCount()),
      q_min_(model.positionMin()),
      q_max_(model.positionMax()),
      data_(model_),
      fk_q_(kin::JointVector::Zero(model.jointCount())),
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

}  // namespace teleop::ik
