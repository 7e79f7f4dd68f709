#include "teleop/ik/slave_ik.hpp"

#include "teleop/kinematics/joint_step.hpp"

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

constexpr int kTaskDim = 6;
/// A step whose norm falls below this [rad] cannot move the EE measurably: stop iterating.
constexpr double kVanishingStep = 1e-14;

}  // namespace

SlaveIk::SlaveIk(const kin::ChainModel& model, const SlaveIkParams& params)
    : params_(params), task_(model, params.orientation_weight, "SlaveIk"), eigen_(kTaskDim), step_(model.jointCount()) {
  params_.validate();
  sigma_sq_.setZero();
  seed_gram_.setZero();
  error_w_.setZero();
  step_.setZero();
}

void SlaveIk::decomposeGram() {
  // J_w = U S V^T gives J_w J_w^T = U S^2 U^T: a 6x6 symmetric eigenproblem whatever N is, about
  // a third of the cost of an SVD of J_w.
  eigen_.compute(task_.gram(), Eigen::ComputeEigenvectors);
  sigma_sq_ = eigen_.eigenvalues().cwiseMax(0.0);  // rounding can leave a zero eigenvalue slightly negative
}

double SlaveIk::minSingularValue() {
  if (seed_sigma_pending_) {
    min_sigma_ = std::sqrt(smallestEigenvalue(seed_gram_));
    seed_sigma_pending_ = false;
  }
  return min_sigma_;
}

double SlaveIk::minSingularValueOfGram() const { return std::sqrt(smallestEigenvalue(task_.gram())); }

void SlaveIk::stepAlongSingularDirections(const Vector6d& gain) {
  const Matrix6d& u = eigen_.eigenvectors();
  const Vector6d task_coefficients = gain.cwiseProduct(u.transpose() * error_w_);
  step_.noalias() = task_.jacobianW().transpose() * (u * task_coefficients);
}

bool SlaveIk::pseudoInverseStep() {
  // Section 4.2.1: J^+ = V W^+ U^T (eq 4.6) with singular values below sigma_max / 25 dropped;
  // V W^+ = J^T U W^+2, so the step needs U and the singular values only.
  const double cut = std::sqrt(sigma_sq_(kTaskDim - 1)) / params_.condition_number_cutoff;
  Vector6d gain;
  bool dropped = false;
  for (int i = 0; i < kTaskDim; ++i) {
    const double sigma = std::sqrt(sigma_sq_(i));
    if (sigma > cut && sigma > 0.0) {
      gain(i) = 1.0 / sigma_sq_(i);
    } else {
      gain(i) = 0.0;
      dropped = true;
    }
  }
  stepAlongSingularDirections(gain);
  // e_p = |(I - J J^+) dx|; halving dx halves e_p, so halve until e_p <= e (seed's steps 5-6).
  const double e_p = (error_w_ - task_.jacobianW() * step_).norm();
  double scale = 1.0;
  int halvings = 0;
  while (e_p * scale > params_.tolerance && halvings < params_.max_halvings) {
    scale *= 0.5;
    ++halvings;
  }
  step_ *= scale;  // theta += J^+ dx
  return dropped || halvings > 0;
}

bool SlaveIk::dampedStep(double lambda2) {
  if (!ldlt_.compute(task_.gram(), -lambda2)) {
    step_.setZero();
    return false;
  }
  step_.noalias() = task_.jacobianW().transpose() * ldlt_.solve(error_w_);
  return true;
}

bool SlaveIk::transposeStep() {
  // eq 4.18: dq = alpha J^T K e with K = I on the weighted task. Buss's alpha minimises the
  // linearised error |e - alpha J J^T e|, so each step cannot increase it (to first order).
  step_.noalias() = task_.jacobianW().transpose() * error_w_;
  const Vector6d jt_e_image = task_.jacobianW() * step_;  // J J^T e
  const double denominator = jt_e_image.squaredNorm();
  if (!(denominator > std::numeric_limits<double>::min())) {
    step_.setZero();  // e in N(J^T): the deadlock the seed describes after eq 4.20
    return false;
  }
  step_ *= params_.transpose_gain * error_w_.dot(jt_e_image) / denominator;
  return false;
}

bool SlaveIk::adaptiveDampingStep(double sigma_min) {
  // eq 4.12 with lambda^2 = 0 for sigma_min >= eps, else (1 - (sigma_min/eps)^2) lambda_max^2
  // (Nakamura & Hanafusa 1986; Maciejewski & Klein 1988): exact pseudo-inverse away from
  // singularities, damping that grows smoothly to lambda_max as sigma_min -> 0. The step
  // J^T U diag(1 / (sigma_i^2 + lambda^2)) U^T e is J^T (J J^T + lambda^2 I)^-1 e, solved without U;
  // with lambda = 0 the system is SPD because sigma_min >= eps > 0.
  const double eps = params_.singular_threshold;
  double lambda2 = 0.0;
  if (sigma_min < eps) {
    const double ratio = sigma_min / eps;
    lambda2 = (1.0 - ratio * ratio) * params_.max_damping * params_.max_damping;
  }
  dampedStep(lambda2);
  return lambda2 > 0.0;
}

SolveResult SlaveIk::solve(const kin::Transform& base_T_target, kin::JointVector& q) {
  SolveResult result;
  result.status = SolveStatus::kNotConverged;
  result.residual = std::numeric_limits<double>::infinity();
  min_sigma_ = 0.0;
  seed_sigma_pending_ = false;
  if (!task_.accepts(base_T_target, q)) return result;

  // A seed outside the limits is first brought inside them.
  bool last_step_clamped = task_.clampToLimits(q);

  bool limited = false;
  double min_sigma = std::numeric_limits<double>::infinity();
  double residual = task_.error(base_T_target, q, error_w_);
  int iterations = 0;
  // pinv steps along the singular directions and adaptive damping needs sigma_min every
  // iteration; dls and transpose only report the conditioning, that of the seed (a solve moves
  // the joints little), kept here and computed when minSingularValue() asks.
  const bool is_pinv = params_.method == SlaveIkMethod::kPseudoInverse;
  const bool is_adaptive = params_.method == SlaveIkMethod::kAdaptiveDamping;
  const auto keepSeedGram = [this] {
    seed_gram_ = task_.gram();
    seed_sigma_pending_ = true;
  };
  while (residual > params_.tolerance && iterations < params_.max_iterations) {
    task_.formJacobian();
    double sigma_min = std::numeric_limits<double>::infinity();
    if (is_pinv) {
      decomposeGram();
      sigma_min = std::sqrt(sigma_sq_(0));
    } else if (is_adaptive) {
      sigma_min = minSingularValueOfGram();
    } else if (iterations == 0) {
      keepSeedGram();
    }
    bool step_limited = false;
    switch (params_.method) {
      case SlaveIkMethod::kPseudoInverse:
        step_limited = pseudoInverseStep();
        break;
      case SlaveIkMethod::kDampedLeastSquares:
        // eq 4.11: dq = J^T (J J^T + lambda^2 I)^-1 e; the 6x6 matrix is SPD for lambda > 0.
        dampedStep(dlsLambda2());
        step_limited = true;  // constant damping shortens every step
        break;
      case SlaveIkMethod::kJacobianTranspose:
        step_limited = transposeStep();
        break;
      case SlaveIkMethod::kAdaptiveDamping:
        step_limited = adaptiveDampingStep(sigma_min);
        break;
    }
    if (!step_.allFinite()) step_.setZero();  // defensive: never let a NaN reach q
    if (kin::scaleStepWithinBound(step_, params_.max_step_rad)) step_limited = true;
    limited = limited || step_limited;
    min_sigma = std::min(min_sigma, sigma_min);
    ++iterations;
    q += step_;
    last_step_clamped = task_.clampToLimits(q);
    residual = task_.error(base_T_target, q, error_w_);
    if (step_.norm() < kVanishingStep) break;
  }
  if (iterations == 0) {  // report the conditioning of the seed even when no step was needed
    task_.formJacobian();
    if (is_pinv || is_adaptive) {
      min_sigma = minSingularValueOfGram();
    } else {
      keepSeedGram();
    }
  }

  result.residual = residual;
  result.iterations = iterations;
  min_sigma_ = seed_sigma_pending_ ? 0.0 : min_sigma;
  result.min_singular_value = seed_sigma_pending_ ? std::numeric_limits<double>::quiet_NaN() : min_sigma;
  if (residual <= params_.tolerance) {
    result.status = SolveStatus::kConverged;
  } else if (last_step_clamped) {
    result.status = SolveStatus::kAtJointLimit;
  } else if (limited) {
    result.status = SolveStatus::kDegraded;
  } else {
    result.status = SolveStatus::kNotConverged;
  }
  return result;
}

}  // namespace teleop::ik
