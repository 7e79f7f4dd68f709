#include "teleop/ik/master_ik.hpp"

#include "teleop/kinematics/joint_step.hpp"
#include "teleop/kinematics/rigid_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"

namespace teleop::ik {
namespace {

constexpr int kConstraintRow = 6;  // index of the single constraint row in J_e and e_y

const MasterIkParams& validated(const MasterIkParams& params) {
  params.validate();
  return params;
}

}  // namespace

MasterIk::MasterIk(const kin::ChainModel& model, const MasterIkParams& params)
    : model_(model),
      params_(validated(params)),
      joint_limit_(model_, params_.joint_limit),
      obstacle_(model_, params_.obstacle),
      joint_volume_(model_, params_.joint_volume),
      data_(model_) {
  const int n = model_.jointCount();
  if (n < 7)
    throw std::invalid_argument("MasterIk: chain '" + model_.name() + "' has " + std::to_string(n) +
                                " joints; the 6-D task plus one constraint row needs at least 7");
  jacobian_.setZero(6, n);
  jacobian_e_.setZero(7, n);
  extended_probe_.setZero(7, n);
  extended_gram_.setIdentity();
  error_e_.setZero();
  gram_.setIdentity();
  gram_ldlt_.compute(gram_);
  q_dot_task_.setZero(n);
  q_dot_.setZero(n);
  q_next_.setZero(n);
  for (ConstraintRow* row : {&joint_limit_row_, &obstacle_row_, &joint_volume_row_}) row->row.setZero(n);
}

bool MasterIk::reset(const kin::JointVector& q0) {
  if (q0.size() != model_.jointCount() || !q0.allFinite()) return false;
  kin::forwardKinematics(model_, q0, data_);
  joint_volume_.setCentre(data_);  // chapter 6.1.3: the centre is joint four at the start
  active_ = MasterConstraint::kNone;
  has_reset_ = true;
  return true;
}

Eigen::Vector3d MasterIk::avoidingPoint(const kin::JointVector& q) {
  kin::forwardKinematics(model_, q, data_);
  return obstacle_.avoidingPoint(data_);
}

Eigen::Vector3d MasterIk::jointVolumePoint(const kin::JointVector& q) {
  kin::forwardKinematics(model_, q, data_);
  return joint_volume_.constrainedPoint(data_);
}

bool MasterIk::enabled(MasterConstraint constraint) const {
  switch (constraint) {
    case MasterConstraint::kJointLimit: return params_.joint_limit.enabled;
    case MasterConstraint::kObstacle: return params_.obstacle.enabled;
    case MasterConstraint::kJointVolume: return params_.joint_volume.enabled;
    case MasterConstraint::kNone: return false;
  }
  return false;
}

ConstraintRow& MasterIk::rowOf(MasterConstraint constraint) {
  switch (constraint) {
    case MasterConstraint::kObstacle: return obstacle_row_;
    case MasterConstraint::kJointVolume: return joint_volume_row_;
    default: return joint_limit_row_;
  }
}

void MasterIk::evaluateConstraints(const kin::JointVector& q) {
  if (params_.joint_limit.enabled) joint_limit_.evaluate(q, joint_limit_row_);
  if (params_.obstacle.enabled) obstacle_.evaluate(model_, data_, obstacle_row_);
  if (params_.joint_volume.enabled) joint_volume_.evaluate(model_, data_, joint_volume_row_);
}

void MasterIk::updateActivation(const kin::JointVector& q_dot_task, int& blocked) {
  struct Margins {
    double activation, release;
  };
  const auto margins = [this](MasterConstraint c) -> Margins {
    switch (c) {
      case MasterConstraint::kJointLimit:
        return {params_.joint_limit.activation_margin, params_.joint_limit.release_margin};
      case MasterConstraint::kObstacle:
        return {params_.obstacle.activation_margin, params_.obstacle.release_margin};
      case MasterConstraint::kJointVolume:
        return {params_.joint_volume.activation_margin, params_.joint_volume.release_margin};
      case MasterConstraint::kNone: break;
    }
    return {0.0, 0.0};
  };

  if (active_ != MasterConstraint::kNone) {
    const ConstraintRow& r = rowOf(active_);
    // Release when well clear, or when on the allowed side and the EE task alone moves away
    // from the threshold (the row would only hold it back).
    const double task_rate = r.margin_sign * r.row.dot(q_dot_task);
    if (r.margin >= margins(active_).release || (r.margin >= 0.0 && task_rate > 0.0))
      active_ = MasterConstraint::kNone;
  }
  // Priority order when several trigger in the same sub-step.
  for (MasterConstraint c :
       {MasterConstraint::kJointLimit, MasterConstraint::kObstacle, MasterConstraint::kJointVolume}) {
    if (!enabled(c) || c == active_) continue;
    if (rowOf(c).margin > margins(c).activation) continue;
    if (active_ == MasterConstraint::kNone) {
      active_ = c;
    } else {
      ++blocked;  // n - m = 1: only one row fits (eq 4.29, v <= n - m)
    }
  }
}

double MasterIk::gainOf(MasterConstraint constraint) const {
  switch (constraint) {
    case MasterConstraint::kJointLimit: return params_.joint_limit.gain;
    case MasterConstraint::kObstacle: return params_.obstacle.gain;
    case MasterConstraint::kJointVolume: return params_.joint_volume.gain;
    case MasterConstraint::kNone: break;
  }
  return 0.0;
}

double MasterIk::errorCapOf(MasterConstraint constraint) const {
  // e_q is in rad; e_o = 0.5 (r^2 - |d_o|^2) ~ r (r - |d_o|) near the threshold, in m^2.
  switch (constraint) {
    case MasterConstraint::kJointLimit: return params_.joint_limit.correction_limit;
    case MasterConstraint::kObstacle: return params_.obstacle.correction_limit * params_.obstacle.radius;
    case MasterConstraint::kJointVolume:
      return params_.joint_volume.correction_limit * params_.joint_volume.radius;
    case MasterConstraint::kNone: break;
  }
  return 0.0;
}

double MasterIk::updateBlend() {
  const auto width = [this](MasterConstraint c) {
    return c == MasterConstraint::kJointLimit ? params_.joint_limit.blend_width
           : c == MasterConstraint::kObstacle ? params_.obstacle.blend_width
                                              : params_.joint_volume.blend_width;
  };
  active_ = MasterConstraint::kNone;
  double best = 0.0;
  for (MasterConstraint c :
       {MasterConstraint::kJointLimit, MasterConstraint::kObstacle, MasterConstraint::kJointVolume}) {
    if (!enabled(c)) continue;
    // s = 0 at margin >= width, 1 at margin <= 0; weight 3s^2 - 2s^3 (C1 at both ends).
    const double s = std::clamp(1.0 - rowOf(c).margin / width(c), 0.0, 1.0);
    const double w = s * s * (3.0 - 2.0 * s);
    if (w > best) {
      best = w;
      active_ = c;
    }
  }
  return best;
}

double MasterIk::extendedMinSingularValue() {
  for (MasterConstraint c :
       {MasterConstraint::kJointLimit, MasterConstraint::kObstacle, MasterConstraint::kJointVolume}) {
    if (!enabled(c)) continue;
    const ConstraintRow& r = rowOf(c);
    extended_probe_.topRows<6>() = jacobian_;
    extended_probe_.row(kConstraintRow) = r.dls_scale * r.row.transpose();
    extended_gram_.noalias() = extended_probe_ * extended_probe_.transpose();
    extended_conditioning_.compute(extended_gram_, Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(extended_conditioning_.eigenvalues()[0], 0.0));
  }
  return 0.0;
}

void MasterIk::solveRate(int rows, kin::JointVector& q_dot) {
  (void)rows;  // rows past the active ones are zero in jacobian_e_ and error_e_
  if (params_.law == MasterIkLaw::kJacobianTranspose) {
    q_dot.noalias() = params_.alpha * (jacobian_e_.transpose() * error_e_);  // eq 4.31
    return;
  }
  // DLS of the extended Jacobian (eq 4.11 applied to J_e): a zero row gets y = 0 / lambda^2 = 0.
  gram_.noalias() = jacobian_e_ * jacobian_e_.transpose();
  gram_.diagonal().array() += params_.damping * params_.damping;
  gram_ldlt_.compute(gram_);
  q_dot.noalias() = jacobian_e_.transpose() * gram_ldlt_.solve(error_e_);
}

void MasterIk::substepRate(const kin::Twist& e, const StepGains& gains, double& weight, int& blocked) {
  // Unconstrained rate (eq 4.18): EE rows only, constraint row zero.
  jacobian_e_.topRows<6>() = jacobian_;
  jacobian_e_.row(kConstraintRow).setZero();
  error_e_.head<3>() = gains.k_p * e.head<3>();
  error_e_.segment<3>(3) = gains.k_r * e.tail<3>();
  error_e_[kConstraintRow] = 0.0;
  solveRate(6, q_dot_task_);

  blocked = 0;
  if (gains.blend) {
    weight = updateBlend();
  } else {
    updateActivation(q_dot_task_, blocked);
    weight = active_ == MasterConstraint::kNone ? 0.0 : 1.0;
  }
  if (active_ == MasterConstraint::kNone) {
    q_dot_ = q_dot_task_;
  } else {
    // Extended Jacobian and error (eqs 4.29-4.33) with the active row.
    const ConstraintRow& r = rowOf(active_);
    const double k_c = gains.of(gainOf(active_));
    const double scale = weight * (gains.dls ? params_.constraint_weight * r.dls_scale : 1.0);
    double e_c = r.error;
    // Blend: only the violation past the threshold drives the row (inside the band the row
    // must not pull towards the threshold).
    if (gains.blend && r.margin >= 0.0) e_c = 0.0;
    const double cap = errorCapOf(active_);
    if (cap > 0.0) e_c = std::clamp(e_c, -cap, cap);
    jacobian_e_.row(kConstraintRow) = scale * r.row.transpose();
    error_e_[kConstraintRow] = k_c * scale * e_c;
    solveRate(7, q_dot_);
  }
  if (!q_dot_.allFinite()) q_dot_.setZero();  // cannot happen with finite inputs; never integrate NaN
}

bool MasterIk::boundRate(const kin::JointVector& v_max, bool& ee_bounded) {
  // Keep the direction, bound the speed by the model's velocity limits.
  const bool velocity_scaled = kin::scaleStepWithinBounds(q_dot_, v_max);
  if (params_.max_ee_speed > 0.0) {
    // Bound the EE's linear speed: a cycle then never jolts the EE by more than max_ee_speed dt.
    const double ee_speed = (jacobian_.topRows<3>() * q_dot_).norm();
    if (ee_speed > params_.max_ee_speed) {
      q_dot_ *= params_.max_ee_speed / ee_speed;
      ee_bounded = true;
    }
  }
  return velocity_scaled;
}

bool MasterIk::integrate(double h, kin::JointVector& q) {
  bool clamped = false;
  q_next_ = q + h * q_dot_;
  for (int j = 0; j < model_.jointCount(); ++j) {
    const kin::JointLimits& lim = model_.limits(j);
    if (q_next_[j] < lim.position_min || q_next_[j] > lim.position_max) {
      q_next_[j] = std::clamp(q_next_[j], lim.position_min, lim.position_max);
      clamped = true;
    }
  }
  q = q_next_;
  return clamped;
}

MasterIkResult MasterIk::step(const kin::Transform& base_T_desired, double dt, kin::JointVector& q) {
  MasterIkResult result;
  if (!kin::isRigidTransform(base_T_desired) || !std::isfinite(dt) || !(dt > 0.0) ||
      q.size() != model_.jointCount() || !q.allFinite()) {
    result.input_rejected = true;
    result.solve.status = SolveStatus::kNotConverged;
    result.active_constraint = active_;
    return result;
  }
  if (!has_reset_) reset(q);

  StepGains gains;
  gains.h = dt / params_.substeps;
  gains.dls = params_.law == MasterIkLaw::kDampedLeastSquares;
  gains.alpha = params_.alpha;
  gains.blend = params_.activation == ConstraintActivation::kBlend;
  gains.k_p = gains.of(params_.position_gain);
  gains.k_r = gains.of(params_.orientation_gain);
  const kin::JointVector v_max = model_.velocityMax() * params_.velocity_limit_scale;
  bool velocity_scaled = false, clamped = false, ee_bounded = false;
  double min_sigma = std::numeric_limits<double>::infinity();
  double extended_sigma = 0.0, weight = 0.0;
  int blocked = 0;

  for (int s = 0; s < params_.substeps; ++s) {
    kin::forwardKinematics(model_, q, data_);
    kin::jacobianBase(model_, data_, jacobian_);
    const kin::Twist e = kin::poseError(base_T_desired, data_.base_T_ee());  // eq 4.15
    if (s == 0) {
      // Conditioning at the start of the step (a step moves the joints little): the singular
      // values of J are the square roots of the eigenvalues of the 6x6 J J^T (ascending; fixed
      // size, no heap; a symmetric eigensolver costs about a third of an SVD).
      jjt_.noalias() = jacobian_ * jacobian_.transpose();
      conditioning_.compute(jjt_, Eigen::EigenvaluesOnly);
      min_sigma = std::sqrt(std::max(conditioning_.eigenvalues()[0], 0.0));
    }
    evaluateConstraints(q);
    if (s == 0) extended_sigma = extendedMinSingularValue();
    substepRate(e, gains, weight, blocked);
    if (boundRate(v_max, ee_bounded)) velocity_scaled = true;
    if (integrate(gains.h, q)) clamped = true;
  }

  // Report the state after the last sub-step.
  kin::forwardKinematics(model_, q, data_);
  const kin::Twist e = kin::poseError(base_T_desired, data_.base_T_ee());
  evaluateConstraints(q);
  result.position_error = e.head<3>().norm();
  result.orientation_error = e.tail<3>().norm();
  result.solve.residual = e.norm();
  result.solve.iterations = params_.substeps;
  result.solve.min_singular_value = std::isfinite(min_sigma) ? min_sigma : 0.0;
  result.active_constraint = active_;
  result.blocked_constraints = blocked;
  result.extended_min_singular_value = extended_sigma;
  result.constraint_weight = active_ == MasterConstraint::kNone ? 0.0 : weight;
  result.ee_speed_bounded = ee_bounded;
  if (params_.joint_limit.enabled) result.joint_limit_margin = joint_limit_row_.distance;
  if (params_.obstacle.enabled) result.obstacle_distance = obstacle_row_.distance;
  if (params_.joint_volume.enabled) result.joint_volume_distance = joint_volume_row_.distance;
  if (active_ != MasterConstraint::kNone) result.constraint_distance = rowOf(active_).distance;

  if (clamped) {
    result.solve.status = SolveStatus::kAtJointLimit;
  } else if (velocity_scaled || ee_bounded) {
    result.solve.status = SolveStatus::kDegraded;
  } else if (result.position_error <= params_.position_tolerance &&
             result.orientation_error <= params_.orientation_tolerance) {
    result.solve.status = SolveStatus::kConverged;
  } else {
    result.solve.status = SolveStatus::kNotConverged;
  }
  return result;
}

}  // namespace teleop::ik
