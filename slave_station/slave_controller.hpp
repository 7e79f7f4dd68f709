#pragma once
#include <cstdint>

#include "teleop/config/deployment_config.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::slave {

/// Where the slave is in its life cycle.
enum class SlaveState {
  kIdle,      ///< not engaged: holds its set-point
  kArmed,     ///< engaged by the operator, waiting for a command that starts at the EE
  kEngaged,   ///< following Cartesian commands
  kHolding,   ///< engaged, but holding still (see HoldReason) until commands resume at the EE
  kEstopped,  ///< emergency stop latched until reset
};

/// Why the slave holds (reported in Status).
enum class HoldReason {
  kNone,
  kTimeout,          ///< no valid command for command_timeout
  kTooFast,          ///< the target moved faster than the EE speed bounds allow
  kOutsideWorkspace, ///< the target left the workspace box
  kTrackingError,    ///< the target is farther than max_tracking_error_m from the set-point EE
  kNewWriter,        ///< another command writer took over: it must re-anchor at the EE
};

const char* toString(SlaveState state);
const char* toString(HoldReason reason);

/// What happened to a command handed to onCommand().
enum class CommandOutcome {
  kFollowed,      ///< becomes the target
  kIgnored,       ///< not engaged (idle, e-stopped, or the mapper is clutched out)
  kRefusedJump,   ///< armed or holding and the target is not at the EE (position or orientation)
  kRefusedUnsafe, ///< engaged and the target breaks a bound (speed, workspace, tracking): now holding
};

/// The slave station's decisions, free of I/O and DDS: the state machine, the IK toward the
/// commanded pose, and the safety limits on what goes to the driver. Whatever commands arrive,
/// and however fast: the target moves no faster than the EE speed bounds (a token bucket over
/// monotonic time) and stays in the workspace box, or the slave holds; every set-point is finite,
/// inside the position limits, and each joint moves by at most velocity_max * (real time since
/// the last set-point). Time is the caller's monotonic clock (ns), so tests inject it.
/// Per-cycle calls are real-time safe.
class SlaveController {
 public:
  /// Throws std::invalid_argument for bad IK parameters (set-up only).
  SlaveController(const kin::ChainModel& model, const config::SlaveStationConfig& config, const kin::JointVector& q0);

  void engage();
  void disengage();
  /// Stops where the arm is: the set-point becomes the measured joints (clamped to the limits).
  void estop(const kin::JointVector& q_measured);
  void reset();
  /// The command stream's writer changed (a restarted mapper, or a takeover after silence):
  /// while engaged, hold, so the new writer's commands are followed only from the EE.
  void onWriterChange();

  /// A validated command (the station has checked finiteness, writer, sequence and age) that
  /// arrived at now_mono_ns.
  CommandOutcome onCommand(const kin::Transform& base_T_target, bool mapper_engaged, std::int64_t now_mono_ns);

  /// One control cycle at now_mono_ns: timeout check, IK, limits. Writes the set-point for the
  /// driver into q_setpoint. Each joint moves by at most velocity_max * dt, dt being the real
  /// time since the previous update (at most two periods; 0 on the first call).
  void update(std::int64_t now_mono_ns, kin::JointVector& q_setpoint);
  /// dt [s] the last update() used.
  double lastDt() const { return last_dt_s_; }

  SlaveState state() const { return state_; }
  HoldReason holdReason() const { return hold_reason_; }
  const ik::SolveResult& lastSolve() const { return last_solve_; }
  /// Smallest singular value of the IK's J_w at the last solve (SlaveIk::minSingularValue(): for
  /// dls and transpose computed here, when a Status asks, not in the cycle).
  double minSingularValue() { return ik_.minSingularValue(); }
  /// Set-point EE pose (slave base frame), the pose the arm is driven to.
  const kin::Transform& setpointPose() const { return data_.base_T_ee(); }
  const kin::Transform& target() const { return base_T_target_; }
  /// Cycles in which the velocity limit cut the IK step.
  std::uint64_t velocityLimitedCycles() const { return velocity_limited_cycles_; }
  std::uint64_t refusedJumps() const { return refused_jumps_; }
  /// Commands that broke a bound (speed, workspace, tracking error) and made the slave hold.
  std::uint64_t unsafeCommands() const { return unsafe_commands_; }
  std::uint64_t timeouts() const { return timeouts_; }

 private:
  void holdHere();
  void hold(HoldReason reason);
  bool inWorkspace(const kin::Transform& base_T_target) const;
  void refillBudget(std::int64_t now_mono_ns);

  const kin::ChainModel& model_;
  config::SlaveStationConfig config_;
  ik::SlaveIk ik_;
  kin::ChainData data_;
  kin::JointVector q_setpoint_;
  kin::JointVector q_ik_;
  kin::JointVector velocity_max_;
  kin::Transform base_T_target_ = kin::Transform::Identity();
  SlaveState state_ = SlaveState::kIdle;
  HoldReason hold_reason_ = HoldReason::kNone;
  bool has_target_ = false;
  std::int64_t last_command_mono_ns_ = 0;
  std::int64_t last_update_mono_ns_ = 0;
  bool updated_once_ = false;
  double last_dt_s_ = 0.0;
  double max_dt_s_;
  // Token buckets of the EE speed bounds: distance [m] and angle [rad] the target may still move.
  double linear_budget_m_ = 0.0;
  double angular_budget_rad_ = 0.0;
  std::int64_t budget_mono_ns_ = 0;
  ik::SolveResult last_solve_;
  std::uint64_t velocity_limited_cycles_ = 0;
  std::uint64_t refused_jumps_ = 0;
  std::uint64_t unsafe_commands_ = 0;
  std::uint64_t timeouts_ = 0;
};

}  // namespace teleop::slave
