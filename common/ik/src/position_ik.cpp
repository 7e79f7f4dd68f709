#include "teleop/ik/position_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "teleop/ik/smallest_eigenvalue.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "teleop/kinematics/rigid_transform.hpp"

namespace teleop::ik {
namespace {

constexpr int kTaskDim = 6;
/// mu [m^2] at the start, its range and its factors after a kept / undone trial. ASSUMPTION:
/// the usual Levenberg-Marquardt schedule (shrink by 3 after a success, grow by 10 after a
/// failure); mu0 = (0.05 m)^2 is SlaveIk dls' tracking lambda, where the Titan's steps are good.
constexpr double kInitialMu = 0.05 * 0.05;
constexpr double kMinMu = 1e-12;
constexpr double kMaxMu = 1e6;
constexpr double kShrink = 1.0 / 3.0;
constexpr double kGrow = 10.0;

}  // namespace

PositionIk::PositionIk(const kin::ChainModel& model, const SlaveIkParams& params)
    : model_(model),
      params_(params),
      joint_count_(model.jointCount()),
      q_min_(model.positionMin()),
      q_max_(model.positionMax()),
      data_(model_),
      jacobian_(kTaskDim, model.jointCount()),
      jacobian_w_(kTaskDim, model.jointCount()),
      step_(model.jointCount()),
      trial_q_(model.jointCount()) {
  params_.validate();
  if (joint_count_ < kTaskDim)
    throw std::invalid_argument("PositionIk: chain '" + model_.name() + "' has " + std::to_string(joint_count_) +
                                " joints; a full 6-D pose needs at least 6");
  const double w = params_.orientation_weight;
  task_weight_ << 1.0, 1.0, 1.0, w, w, w;
  gram_.setZero();
  error_w_.setZero();
  trial_error_w_.setZero();
}

double PositionIk::taskError(const kin::Transform& base_T_target, const kin::JointVector& q, Vector6d& error_w) {
  kin::forwardKinematics(model_, q, data_);
  error_w = kin::poseError(base_T_target, data_.base_T_ee()).cwiseProduct(task_weight_);
  return error_w.norm();
}

void PositionIk::weightedJacobian() {
  kin::jacobianBase(model_, data_, jacobian_);
  jacobian_w_ = task_weight_.asDiagonal() * jacobian_;
  gram_.noalias() = jacobian_w_ * jacobian_w_.transpose();
}

SolveResult PositionIk::solve(const kin::Transform& base_T_target, kin::JointVector& q) {
  SolveResult result;
  result.status = SolveStatus::kNotConverged;
  result.residual = std::numeric_limits<double>::infinity();
  if (q.size() != joint_count_ || !q.allFinite() || !kin::isRigidTransform(base_T_target)) return result;

  bool last_clamped = (q.array() < q_min_.array()).any() || (q.array() > q_max_.array()).any();
  q = q.cwiseMax(q_min_).cwiseMin(q_max_);
  double residual = taskError(base_T_target, q, error_w_);
  weightedJacobian();  // data_ holds the FK of q whenever the Jacobian is formed
  result.min_singular_value = std::sqrt(smallestEigenvalue(gram_));

  double mu = kInitialMu;
  int trials = 0;
  while (residual > params_.tolerance && trials < params_.max_iterations) {
    ++trials;
    if (!ldlt_.compute(gram_, -mu)) break;  // NaN in J: nothing to step along
    step_.noalias() = jacobian_w_.transpose() * ldlt_.solve(error_w_);
    trial_q_ = q + step_;
    const bool clamped = (trial_q_.array() < q_min_.array()).any() || (trial_q_.array() > q_max_.array()).any();
    trial_q_ = trial_q_.cwiseMax(q_min_).cwiseMin(q_max_);
    const double trial_residual = taskError(base_T_target, trial_q_, trial_error_w_);
    if (trial_residual < residual) {  // keep: closer to Gauss-Newton next time
      q = trial_q_;
      residual = trial_residual;
      error_w_ = trial_error_w_;
      last_clamped = clamped;
      mu = std::max(kMinMu, mu * kShrink);
      weightedJacobian();
    } else {  // undo: data_ holds the trial's FK, so the Jacobian of q is kept as it was
      mu *= kGrow;
      if (mu > kMaxMu) break;  // no step of any length lowers the error: a local minimum
    }
  }

  result.residual = residual;
  result.iterations = trials;
  if (residual <= params_.tolerance) {
    result.status = SolveStatus::kConverged;
  } else if (last_clamped) {
    result.status = SolveStatus::kAtJointLimit;
  }
  return result;
}

}  // namespace teleop::ik
