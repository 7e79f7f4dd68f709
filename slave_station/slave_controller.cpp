#include "slave_controller.hpp"

#include <algorithm>

#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::slave {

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

SlaveController::SlaveController(const kin::ChainModel& model, const config::SlaveStationConfig& config,
                                 const kin::JointVector& q0)
    : model_(model),
      config_(config),
      ik_(model, config.ik),
      data_(model),
      q_setpoint_(q0),
      q_ik_(q0),
      velocity_max_(model.velocityMax()) {
  holdHere();
}

void SlaveController::holdHere() {
  kin::forwardKinematics(model_, q_setpoint_, data_);
  q_ik_ = q_setpoint_;
  base_T_target_ = data_.base_T_ee();
  has_target_ = false;
}

void SlaveController::engage() {
  if (state_ == SlaveState::kIdle) {
    holdHere();
    state_ = SlaveState::kArmed;
  }
}

void SlaveController::disengage() {
  if (state_ != SlaveState::kEstopped) {
    holdHere();
    state_ = SlaveState::kIdle;
  }
}

void SlaveController::estop() {
  holdHere();
  state_ = SlaveState::kEstopped;
}

void SlaveController::reset() {
  if (state_ == SlaveState::kEstopped) {
    holdHere();
    state_ = SlaveState::kIdle;
  }
}

CommandOutcome SlaveController::onCommand(const kin::Transform& base_T_target, bool mapper_engaged, std::int64_t now_ns) {
  if (!mapper_engaged || state_ == SlaveState::kIdle || state_ == SlaveState::kEstopped) return CommandOutcome::kIgnored;
  if (state_ == SlaveState::kArmed || state_ == SlaveState::kHolding) {
    // Resume only from where the arm is: a target elsewhere would make the arm jump.
    const double jump = (base_T_target.translation() - setpointPose().translation()).norm();
    if (jump > config_.max_resume_jump_m) {
      ++refused_jumps_;
      return CommandOutcome::kRefusedJump;
    }
    state_ = SlaveState::kEngaged;
  }
  base_T_target_ = base_T_target;
  has_target_ = true;
  last_command_ns_ = now_ns;
  return CommandOutcome::kFollowed;
}

void SlaveController::update(std::int64_t now_ns, double dt, kin::JointVector& q_setpoint) {
  if (state_ == SlaveState::kEngaged &&
      now_ns - last_command_ns_ > static_cast<std::int64_t>(config_.command_timeout_s * 1e9)) {
    ++timeouts_;
    holdHere();
    state_ = SlaveState::kHolding;
  }
  if (state_ == SlaveState::kEngaged && has_target_) {
    // eq 4.4-4.5 at position level: iterate the configured IK from the last solution.
    last_solve_ = ik_.solve(base_T_target_, q_ik_);
    // Never faster than the velocity limits: scale the whole step, keeping its direction.
    kin::JointVector step = q_ik_ - q_setpoint_;
    double scale = 1.0;
    for (Eigen::Index j = 0; j < step.size(); ++j) {
      const double max_step = velocity_max_[j] * dt;
      if (std::abs(step[j]) > max_step) scale = std::min(scale, max_step / std::abs(step[j]));
    }
    if (scale < 1.0) {
      ++velocity_limited_cycles_;
      step *= scale;
    }
    q_setpoint_ += step;
    kin::forwardKinematics(model_, q_setpoint_, data_);
  }
  q_setpoint = q_setpoint_;
}

}  // namespace teleop::slave
