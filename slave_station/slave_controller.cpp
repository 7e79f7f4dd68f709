#include "slave_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/time/duration.hpp"

namespace teleop::slave {
namespace {

// Angle [rad] of the rotation between two orientations.
double angleBetween(const kin::Transform& a, const kin::Transform& b) {
  const Eigen::Matrix3d relative = a.linear().transpose() * b.linear();
  const double cosine = std::clamp((relative.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(cosine);
}

bool usable(const kin::JointVector& q, int joint_count) { return q.size() == joint_count && q.allFinite(); }

}  // namespace

const char* toString(SlaveState state) {
  switch (state) {
    case SlaveState::kIdle:
      return "idle";
    case SlaveState::kArmed:
      return "armed";
    case SlaveState::kEngaged:
      return "engaged";
    case SlaveState::kHolding:
      return "holding";
    case SlaveState::kEstopped:
      return "estopped";
    case SlaveState::kFaulted:
      return "fault";
  }
  return "unknown";
}

const char* toString(HoldReason reason) {
  switch (reason) {
    case HoldReason::kNone:
      return "none";
    case HoldReason::kTimeout:
      return "command_timeout";
    case HoldReason::kTooFast:
      return "target_too_fast";
    case HoldReason::kOutsideWorkspace:
      return "outside_workspace";
    case HoldReason::kTrackingError:
      return "tracking_error";
    case HoldReason::kNewWriter:
      return "new_command_writer";
  }
  return "unknown";
}

const char* toString(FaultReason reason) {
  switch (reason) {
    case FaultReason::kNone:
      return "none";
    case FaultReason::kJointDivergence:
      return "joint_divergence";
    case FaultReason::kMeasurementInvalid:
      return "measurement_invalid";
    case FaultReason::kRepeatedBreaches:
      return "repeated_breaches";
    case FaultReason::kDriverFault:
      return "driver_fault";
  }
  return "unknown";
}

SlaveController::SlaveController(const kin::ChainModel& model, const ControllerParams& params,
                                 const kin::JointVector& q_measured)
    : model_(model),
      params_(params),
      ik_(model, params.ik),
      data_(model),
      limiter_(model),
      divergence_(params.max_joint_divergence_rad, params.divergence_fault_time),
      budget_(params.max_ee_speed_m_s, params.max_ee_angular_speed_rad_s, time::toSeconds(params.ee_burst)),
      breaches_(params.breach_fault_count, params.breach_fault_window),
      q_ik_(q_measured),
      max_dt_s_(2.0 / params.rate_hz) {
  if (!usable(q_measured, model.jointCount())) {
    throw std::invalid_argument("slave controller: the measured start joints are not " +
                                std::to_string(model.jointCount()) + " finite values");
  }
  seed(q_measured);
}

void SlaveController::seed(const kin::JointVector& q_measured) {
  limiter_.restAt(q_measured);
  q_ik_ = limiter_.position();
  kin::forwardKinematics(model_, q_ik_, data_);
  base_T_target_ = data_.base_T_ee();
  base_T_travel_from_ = data_.base_T_ee();
  has_target_ = false;
  seed_when_at_rest_ = false;
  divergence_.clear();
}

void SlaveController::stopFollowing() {
  base_T_target_ = data_.base_T_ee();
  has_target_ = false;
}

void SlaveController::hold(HoldReason reason) {
  stopFollowing();
  state_ = SlaveState::kHolding;
  hold_reason_ = reason;
}

void SlaveController::fault(FaultReason reason) {
  stopFollowing();
  state_ = SlaveState::kFaulted;
  hold_reason_ = HoldReason::kNone;
  fault_reason_ = reason;
  ++faults_;
}

void SlaveController::engage(const kin::JointVector& q_measured) {
  if (state_ != SlaveState::kIdle) return;
  stopFollowing();
  state_ = SlaveState::kArmed;
  hold_reason_ = HoldReason::kNone;
  // Start from where the arm is. A set-point still stopping (an engage right after a disengage)
  // keeps stopping: the arm follows it, and jumping it to the lagging arm would jolt the valves.
  if (limiter_.atRest() && usable(q_measured, model_.jointCount())) {
    seed(q_measured);
  } else {
    seed_when_at_rest_ = true;
  }
}

void SlaveController::disengage() {
  if (state_ == SlaveState::kEstopped || state_ == SlaveState::kFaulted) return;
  stopFollowing();
  state_ = SlaveState::kIdle;
  hold_reason_ = HoldReason::kNone;
}

void SlaveController::estop() {
  stopFollowing();
  state_ = SlaveState::kEstopped;
  hold_reason_ = HoldReason::kNone;
}

void SlaveController::driverFault() {
  if (state_ == SlaveState::kFaulted && fault_reason_ == FaultReason::kDriverFault) return;
  fault(FaultReason::kDriverFault);
}

void SlaveController::reset(const kin::JointVector& q_measured) {
  if (state_ != SlaveState::kEstopped && state_ != SlaveState::kFaulted) return;
  // Nothing was written to the arm since a driver fault: its set-point is wherever it is now.
  const bool driver_fault = state_ == SlaveState::kFaulted && fault_reason_ == FaultReason::kDriverFault;
  if (driver_fault && usable(q_measured, model_.jointCount())) limiter_.restAt(q_measured);
  state_ = SlaveState::kIdle;
  hold_reason_ = HoldReason::kNone;
  fault_reason_ = FaultReason::kNone;
  breaches_.clear();
  // The arm may have moved (sagged, been pushed, a joint stuck) while stopped: the set-point
  // starts again from where it is, never driving it back.
  if (limiter_.atRest() && usable(q_measured, model_.jointCount())) {
    seed(q_measured);
  } else {
    seed_when_at_rest_ = true;
  }
}

void SlaveController::onWriterChange() {
  if (state_ == SlaveState::kEngaged) hold(HoldReason::kNewWriter);
}

bool SlaveController::inWorkspace(const kin::Transform& base_T_target) const {
  const Eigen::Vector3d p = base_T_target.translation();
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    if (!(p[i] >= params_.workspace_min_m[axis] && p[i] <= params_.workspace_max_m[axis])) return false;
  }
  return true;
}

CommandOutcome SlaveController::onCommand(const kin::Transform& base_T_target, bool mapper_engaged,
                                          std::int64_t now_mono_ns) {
  if (!mapper_engaged || state_ == SlaveState::kIdle || state_ == SlaveState::kEstopped ||
      state_ == SlaveState::kFaulted) {
    return CommandOutcome::kIgnored;
  }
  // Every followed target is charged its travel from the previous one (from the set-point EE
  // after a seed), resumes included; only time refills the budget.
  budget_.refill(now_mono_ns);
  const double travel_m = (base_T_target.translation() - base_T_travel_from_.translation()).norm();
  const double travel_rad = angleBetween(base_T_travel_from_, base_T_target);
  if (state_ == SlaveState::kArmed || state_ == SlaveState::kHolding) {
    // Resume only from where the arm is, in position and orientation: a target elsewhere would
    // make the arm jump or swing.
    const double jump = (base_T_target.translation() - setpointPose().translation()).norm();
    if (jump > params_.max_resume_jump_m ||
        angleBetween(base_T_target, setpointPose()) > params_.max_resume_angle_rad ||
        !inWorkspace(base_T_target) || !budget_.allows(travel_m, travel_rad)) {
      ++refused_jumps_;
      return CommandOutcome::kRefusedJump;
    }
    state_ = SlaveState::kEngaged;
    hold_reason_ = HoldReason::kNone;
    q_ik_ = limiter_.position();
  } else {
    // Engaged: the target may move only as fast as the EE speed bounds over real time.
    HoldReason breach = HoldReason::kNone;
    if (!inWorkspace(base_T_target)) {
      breach = HoldReason::kOutsideWorkspace;
    } else if (!budget_.allows(travel_m, travel_rad)) {
      breach = HoldReason::kTooFast;
    } else if ((base_T_target.translation() - setpointPose().translation()).norm() >
               params_.max_tracking_error_m) {
      breach = HoldReason::kTrackingError;
    }
    if (breach != HoldReason::kNone) {
      ++unsafe_commands_;
      // One breach is a glitch the mapper recovers from by re-anchoring; a sender that keeps
      // breaching is wrong, and the operator must look before anything moves again.
      if (breaches_.noteBreach(now_mono_ns)) {
        fault(FaultReason::kRepeatedBreaches);
      } else {
        hold(breach);
      }
      return CommandOutcome::kRefusedUnsafe;
    }
  }
  budget_.charge(travel_m, travel_rad);
  base_T_target_ = base_T_target;
  base_T_travel_from_ = base_T_target;
  has_target_ = true;
  last_command_mono_ns_ = now_mono_ns;
  return CommandOutcome::kFollowed;
}

void SlaveController::update(std::int64_t now_mono_ns, const kin::JointVector& q_measured,
                             kin::JointVector& q_setpoint) {
  // Real elapsed time since the previous set-point: no lower bound (a flood of cycles gets
  // proportionally small steps); the upper bound only shortens the step after a stall.
  last_dt_s_ = updated_once_
                   ? std::clamp(time::secondsBetween(last_update_mono_ns_, now_mono_ns), 0.0, max_dt_s_)
                   : 0.0;
  last_update_mono_ns_ = now_mono_ns;
  updated_once_ = true;
  // The arm against the set-point it was last commanded (an e-stopped arm is the cell's to hold;
  // reset takes the set-point from wherever it went).
  if (state_ != SlaveState::kEstopped && state_ != SlaveState::kFaulted) {
    if (!usable(q_measured, model_.jointCount())) {
      fault(FaultReason::kMeasurementInvalid);
    } else if (divergence_.beyondForTooLong(q_measured, limiter_.position(), now_mono_ns)) {
      fault_joint_ = divergence_.worstJoint();
      fault_divergence_rad_ = divergence_.worstDivergence();
      fault(FaultReason::kJointDivergence);
    }
  }
  if (state_ == SlaveState::kEngaged &&
      now_mono_ns - last_command_mono_ns_ > params_.command_timeout.count()) {
    ++timeouts_;
    hold(HoldReason::kTimeout);
  }
  if (following()) {
    // eq 4.4-4.5 at position level: iterate the configured IK from the last solution.
    last_solve_ = ik_.solve(base_T_target_, q_ik_);
    const LimitedBy limited = limiter_.track(q_ik_, last_dt_s_);
    if (limited.velocity) ++velocity_limited_cycles_;
    if (limited.acceleration) ++acceleration_limited_cycles_;
    kin::forwardKinematics(model_, limiter_.position(), data_);
  } else {
    // Holding, idle, e-stopped or faulted: stop at the acceleration limits, not at once. (At rest
    // too: the limiter counts every step's length.)
    const bool moving = !limiter_.atRest();
    limiter_.brake(last_dt_s_);
    if (moving) {
      kin::forwardKinematics(model_, limiter_.position(), data_);
      stopFollowing();
    }
  }
  if (seed_when_at_rest_ && limiter_.atRest() && state_ != SlaveState::kEngaged &&
      usable(q_measured, model_.jointCount())) {
    seed(q_measured);
  }
  q_setpoint = limiter_.position();
}

}  // namespace teleop::slave
