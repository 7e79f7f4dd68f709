#include "slave_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "teleop/config/duration.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/joint_step.hpp"

namespace teleop::slave {
namespace {

// Angle [rad] of the rotation between two orientations.
double angleBetween(const kin::Transform& a, const kin::Transform& b) {
  const Eigen::Matrix3d relative = a.linear().transpose() * b.linear();
  const double cosine = std::clamp((relative.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(cosine);
}

}  // namespace

const char* toString(SlaveState state) {
  switch (state) {
    case SlaveState::kIdle: return "idle";
    case SlaveState::kArmed: return "armed";
    case SlaveState::kEngaged: return "engaged";
    case SlaveState::kHolding: return "holding";
    case SlaveState::kEstopped: return "estopped";
  }
  return "unknown";
}

const char* toString(HoldReason reason) {
  switch (reason) {
    case HoldReason::kNone: return "none";
    case HoldReason::kTimeout: return "command_timeout";
    case HoldReason::kTooFast: return "target_too_fast";
    case HoldReason::kOutsideWorkspace: return "outside_workspace";
    case HoldReason::kTrackingError: return "tracking_error";
    case HoldReason::kNewWriter: return "new_command_writer";
  }
  return "unknown";
}

SlaveController::SlaveController(const kin::ChainModel& model, const config::SlaveStationConfig& config,
                                 const kin::JointVector& q0)
    : model_(model),
      config_(config),
      ik_(model, config.ik),
      data_(model),
      q_setpoint_(q0),
      q_ik_(q0),
      velocity_max_(model.velocityMax()),
      max_dt_s_(2.0 / config.rate_hz) {
  holdHere();
}

void SlaveController::holdHere() {
  kin::forwardKinematics(model_, q_setpoint_, data_);
  q_ik_ = q_setpoint_;
  base_T_target_ = data_.base_T_ee();
  has_target_ = false;
}

void SlaveController::hold(HoldReason reason) {
  holdHere();
  state_ = SlaveState::kHolding;
  hold_reason_ = reason;
}

void SlaveController::engage() {
  if (state_ == SlaveState::kIdle) {
    holdHere();
    state_ = SlaveState::kArmed;
    hold_reason_ = HoldReason::kNone;
  }
}

void SlaveController::disengage() {
  if (state_ != SlaveState::kEstopped) {
    holdHere();
    state_ = SlaveState::kIdle;
    hold_reason_ = HoldReason::kNone;
  }
}

void SlaveController::estop(const kin::JointVector& q_measured) {
  if (q_measured.size() == q_setpoint_.size() && q_measured.allFinite()) {
    q_setpoint_ = q_measured.cwiseMax(model_.positionMin()).cwiseMin(model_.positionMax());
  }
  holdHere();
  state_ = SlaveState::kEstopped;
  hold_reason_ = HoldReason::kNone;
}

void SlaveController::reset() {
  if (state_ == SlaveState::kEstopped) {
    holdHere();
    state_ = SlaveState::kIdle;
  }
}

void SlaveController::onWriterChange() {
  if (state_ == SlaveState::kEngaged) hold(HoldReason::kNewWriter);
}

bool SlaveController::inWorkspace(const kin::Transform& base_T_target) const {
  const Eigen::Vector3d p = base_T_target.translation();
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    if (!(p[i] >= config_.workspace_min_m[axis] && p[i] <= config_.workspace_max_m[axis])) return false;
  }
  return true;
}

void SlaveController::refillBudget(std::int64_t now_mono_ns) {
  const double elapsed_s = std::max(0.0, static_cast<double>(now_mono_ns - budget_mono_ns_) * 1e-9);
  budget_mono_ns_ = now_mono_ns;
  linear_budget_m_ = std::min(config_.max_ee_speed_m_s * config::toSeconds(config_.ee_burst),
                              linear_budget_m_ + config_.max_ee_speed_m_s * elapsed_s);
  angular_budget_rad_ = std::min(config_.max_ee_angular_speed_rad_s * config::toSeconds(config_.ee_burst),
                                 angular_budget_rad_ + config_.max_ee_angular_speed_rad_s * elapsed_s);
}

CommandOutcome SlaveController::onCommand(const kin::Transform& base_T_target, bool mapper_engaged,
                                          std::int64_t now_mono_ns) {
  if (!mapper_engaged || state_ == SlaveState::kIdle || state_ == SlaveState::kEstopped) return CommandOutcome::kIgnored;
  if (state_ == SlaveState::kArmed || state_ == SlaveState::kHolding) {
    // Resume only from where the arm is, in position and orientation: a target elsewhere would
    // make the arm jump or swing.
    const double jump = (base_T_target.translation() - setpointPose().translation()).norm();
    if (jump > config_.max_resume_jump_m || angleBetween(base_T_target, setpointPose()) > config_.max_resume_angle_rad ||
        !inWorkspace(base_T_target)) {
      ++refused_jumps_;
      return CommandOutcome::kRefusedJump;
    }
    state_ = SlaveState::kEngaged;
    hold_reason_ = HoldReason::kNone;
    // A resumed stream starts with a full burst allowance.
    budget_mono_ns_ = now_mono_ns;
    linear_budget_m_ = config_.max_ee_speed_m_s * config::toSeconds(config_.ee_burst);
    angular_budget_rad_ = config_.max_ee_angular_speed_rad_s * config::toSeconds(config_.ee_burst);
  } else {
    // Engaged: the target may move only as fast as the EE speed bounds over real time.
    refillBudget(now_mono_ns);
    const double step_m = (base_T_target.translation() - base_T_target_.translation()).norm();
    const double step_rad = angleBetween(base_T_target_, base_T_target);
    HoldReason breach = HoldReason::kNone;
    if (!inWorkspace(base_T_target)) {
      breach = HoldReason::kOutsideWorkspace;
    } else if (step_m > linear_budget_m_ || step_rad > angular_budget_rad_) {
      breach = HoldReason::kTooFast;
    } else if ((base_T_target.translation() - setpointPose().translation()).norm() > config_.max_tracking_error_m) {
      breach = HoldReason::kTrackingError;
    }
    if (breach != HoldReason::kNone) {
      ++unsafe_commands_;
      hold(breach);
      return CommandOutcome::kRefusedUnsafe;
    }
    linear_budget_m_ -= step_m;
    angular_budget_rad_ -= step_rad;
  }
  base_T_target_ = base_T_target;
  has_target_ = true;
  last_command_mono_ns_ = now_mono_ns;
  return CommandOutcome::kFollowed;
}

void SlaveController::update(std::int64_t now_mono_ns, kin::JointVector& q_setpoint) {
  // Real elapsed time since the previous set-point: no lower bound (a flood of cycles gets
  // proportionally small steps); the upper bound only shortens the step after a stall.
  last_dt_s_ = updated_once_ ? std::clamp(config::secondsBetween(last_update_mono_ns_, now_mono_ns), 0.0, max_dt_s_)
                             : 0.0;
  last_update_mono_ns_ = now_mono_ns;
  updated_once_ = true;
  if (state_ == SlaveState::kEngaged &&
      now_mono_ns - last_command_mono_ns_ > config_.command_timeout.count()) {
    ++timeouts_;
    hold(HoldReason::kTimeout);
  }
  if (state_ == SlaveState::kEngaged && has_target_) {
    // eq 4.4-4.5 at position level: iterate the configured IK from the last solution.
    last_solve_ = ik_.solve(base_T_target_, q_ik_);
    // Never faster than the velocity limits: scale the whole step, keeping its direction.
    kin::JointVector step = q_ik_ - q_setpoint_;
    if (kin::scaleStepWithinBounds(step, velocity_max_ * last_dt_s_)) ++velocity_limited_cycles_;
    q_setpoint_ += step;
    kin::forwardKinematics(model_, q_setpoint_, data_);
  }
  q_setpoint = q_setpoint_;
}

}  // namespace teleop::slave
