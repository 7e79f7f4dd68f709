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

namespace teleop::ik {
namespace {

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
    : params_(params), task_(model, params.orientation_weight, "PositionIk"), step_(model.jointCount()),
      trial_q_(model.jointCount()) {
  params_.validate();
  error_w_.setZero();
  trial_error_w_.setZero();
}

SolveResult PositionIk::solve(const kin::Transform& base_T_target, kin::JointVector& q) {
  SolveResult result;
  result.status = SolveStatus::kNotConverged;
  result.residual = std::numeric_limits<double>::infinity();
  if (!task_.accepts(base_T_target, q)) return result;

  bool last_clamped = task_.clampToLimits(q);
  double residual = task_.error(base_T_target, q, error_w_);
  task_.formJacobian();  // the task holds the FK of q whenever the Jacobian is formed
  result.min_singular_value = std::sqrt(smallestEigenvalue(task_.gram()));

  double mu = kInitialMu;
  int trials = 0;
  while (residual > params_.tolerance && trials < params_.max_iterations) {
    ++trials;
    if (!ldlt_.compute(task_.gram(), -mu)) break;  // NaN in J: nothing to step along
    step_.noalias() = task_.jacobianW().transpose() * ldlt_.solve(error_w_);
    trial_q_ = q + step_;
    const bool clamped = task_.clampToLimits(trial_q_);
    const double trial_residual = task_.error(base_T_target, trial_q_, trial_error_w_);
    if (trial_residual < residual) {  // keep: closer to Gauss-Newton next time
      q = trial_q_;
      residual = trial_residual;
      error_w_ = trial_error_w_;
      last_clamped = clamped;
      mu = std::max(kMinMu, mu * kShrink);
      task_.formJacobian();
    } else {  // undo: the task holds the trial's FK, so the Jacobian of q is kept as it was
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
