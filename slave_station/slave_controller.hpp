#pragma once
#include <cstdint>

#include "breach_history.hpp"
#include "divergence_monitor.hpp"
#include "ee_travel_budget.hpp"
#include "setpoint_limiter.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/slave/controller_params.hpp"

namespace teleop::slave {

/// Where the slave is in its life cycle.
enum class SlaveState {
  kIdle,      ///< not engaged: holds its set-point
  kArmed,     ///< engaged by the operator, waiting for a command that starts at the EE
  kEngaged,   ///< following Cartesian commands
  kHolding,   ///< engaged, but holding still (see HoldReason) until commands resume at the EE
  kEstopped,  ///< emergency stop latched until reset
  kFaulted,   ///< a fault (see FaultReason) latched until an operator RESET
};

/// Why the slave holds (reported in Status).
enum class HoldReason {
  kNone,
  kTimeout,           ///< no valid command for command_timeout
  kTooFast,           ///< the target moved faster than the EE speed bounds allow
  kOutsideWorkspace,  ///< the target left the workspace box
  kTrackingError,     ///< the target is farther than max_tracking_error_m from the set-point EE
  kNewWriter,         ///< another command writer took over: it must re-anchor at the EE
};

/// Why the slave faulted (reported in Status as STATION_FAULT with this reason).
enum class FaultReason {
  kNone,
  kJointDivergence,     ///< a measured joint stayed beyond max_joint_divergence_rad of its set-point
  kMeasurementInvalid,  ///< the driver's joints are not finite or of the wrong count
  kRepeatedBreaches,    ///< breach_fault_count unsafe commands within breach_fault_window
  kDriverFault,         ///< the driver failed: the arm's fault, a stale or non-finite measurement,
                        ///< an overrun or a failed call (nothing is written to it until RESET)
};

const char* toString(SlaveState state);
const char* toString(HoldReason reason);
const char* toString(FaultReason reason);

/// What happened to a command handed to onCommand().
enum class CommandOutcome {
  kFollowed,       ///< becomes the target
  kIgnored,        ///< not engaged (idle, e-stopped, faulted, or the mapper is clutched out)
  kRefusedJump,    ///< armed or holding and the target is not at the EE (position or orientation),
                   ///< or the EE travel budget does not cover the resume
  kRefusedUnsafe,  ///< engaged and the target breaks a bound (speed, workspace, tracking): now
                   ///< holding, or faulted when such breaches repeat
};

/// The slave station's decisions, free of I/O and DDS: the state machine, the IK toward the
/// commanded pose, and the safety limits on what goes to the driver.
/// - The set-point starts at the measured joints, and is taken from them again at reset and at
///   engage (when at rest): the station never drives the arm to a pose of its own.
/// - Whatever commands arrive, and however fast: the target travels no farther than the EE speed
///   bounds allow over monotonic time plus one burst (resumes included), and stays in the
///   workspace box, or the slave holds; repeated breaches latch a fault.
/// - Every set-point is finite, inside the position limits, and moves as the arm can
///   (SetpointLimiter: velocity, acceleration, stopping distance) over the real time between
///   updates. Holds, disengage, e-stop and faults stop it at the acceleration limits.
/// - A measured joint far from its set-point for too long latches a fault.
/// Time is the caller's monotonic clock (ns), so tests inject it. Per-cycle calls are real-time safe.
class SlaveController {
 public:
  /// q_measured: the arm's joints at start, where the set-point starts. Throws
  /// std::invalid_argument for bad IK parameters or a model without acceleration limits (set-up only).
  SlaveController(const kin::ChainModel& model, const ControllerParams& params,
                  const kin::JointVector& q_measured);

  /// Idle -> armed. A set-point at rest is taken from q_measured (the arm's joints now).
  void engage(const kin::JointVector& q_measured);
  void disengage();
  /// Latches the e-stop: the set-point decelerates at the acceleration limits to a stop (a
  /// category 1 stop, docs/safety.md) and stays there until reset.
  void estop();
  /// Clears an e-stop or a fault (-> idle); the set-point is then taken from q_measured (once at
  /// rest, if it is still stopping).
  void reset(const kin::JointVector& q_measured);
  /// The driver failed (the station writes nothing more to it): latches kDriverFault. The reset
  /// after it starts the set-point at the measured joints at once (the arm was not driven since).
  void driverFault();
  /// The command stream's writer changed (a restarted mapper, or a takeover after silence):
  /// while engaged, hold, so the new writer's commands are followed only from the EE.
  void onWriterChange();

  /// A validated command (the station has checked finiteness, writer, sequence and age) that
  /// arrived at now_mono_ns.
  CommandOutcome onCommand(const kin::Transform& base_T_target, bool mapper_engaged,
                           std::int64_t now_mono_ns);

  /// One control cycle at now_mono_ns, q_measured the arm's joints read after the previous
  /// set-point: divergence and timeout checks, IK, limits. Writes the set-point for the driver
  /// into q_setpoint. dt is the real time since the previous update (at most two periods; 0 on
  /// the first call).
  void update(std::int64_t now_mono_ns, const kin::JointVector& q_measured, kin::JointVector& q_setpoint);
  /// dt [s] the last update() used.
  double lastDt() const { return last_dt_s_; }

  SlaveState state() const { return state_; }
  HoldReason holdReason() const { return hold_reason_; }
  FaultReason faultReason() const { return fault_reason_; }
  /// For a divergence fault: the joint (0-based) and its distance from the set-point [rad].
  int faultJoint() const { return fault_joint_; }
  double faultDivergence() const { return fault_divergence_rad_; }
  const ik::SolveResult& lastSolve() const { return last_solve_; }
  /// Smallest singular value of the IK's J_w at the last solve (SlaveIk::minSingularValue(): for
  /// dls and transpose computed here, when a Status asks, not in the cycle).
  double minSingularValue() { return ik_.minSingularValue(); }
  /// Set-point EE pose (slave base frame), the pose the arm is driven to.
  const kin::Transform& setpointPose() const { return data_.base_T_ee(); }
  /// Set-point joint velocities [rad/s].
  const kin::JointVector& setpointVelocity() const { return limiter_.velocity(); }
  /// The followed target while engaged; the set-point EE otherwise.
  const kin::Transform& target() const { return base_T_target_; }
  /// Cycles in which the velocity limits or the stopping distance slowed the IK step.
  std::uint64_t velocityLimitedCycles() const { return velocity_limited_cycles_; }
  /// Cycles in which an acceleration limit cut a joint's velocity change.
  std::uint64_t accelerationLimitedCycles() const { return acceleration_limited_cycles_; }
  std::uint64_t refusedJumps() const { return refused_jumps_; }
  /// Commands that broke a bound (speed, workspace, tracking error) and made the slave hold.
  std::uint64_t unsafeCommands() const { return unsafe_commands_; }
  std::uint64_t timeouts() const { return timeouts_; }
  std::uint64_t faults() const { return faults_; }

 private:
  /// Not following: the target is the set-point EE, the IK restarts from the set-point.
  void stopFollowing();
  void hold(HoldReason reason);
  void fault(FaultReason reason);
  /// The set-point at rest at q_measured (clamped to the limits); the travel budget's reference
  /// is its EE.
  void seed(const kin::JointVector& q_measured);
  bool inWorkspace(const kin::Transform& base_T_target) const;
  bool following() const { return state_ == SlaveState::kEngaged && has_target_; }

  const kin::ChainModel& model_;
  ControllerParams params_;
  ik::SlaveIk ik_;
  kin::ChainData data_;
  SetpointLimiter limiter_;
  DivergenceMonitor divergence_;
  EeTravelBudget budget_;
  BreachHistory breaches_;
  kin::JointVector q_ik_;
  kin::Transform base_T_target_ = kin::Transform::Identity();
  /// The pose the next followed target's travel is measured from: the last followed target, or
  /// the set-point EE after a seed.
  kin::Transform base_T_travel_from_ = kin::Transform::Identity();
  SlaveState state_ = SlaveState::kIdle;
  HoldReason hold_reason_ = HoldReason::kNone;
  FaultReason fault_reason_ = FaultReason::kNone;
  int fault_joint_ = 0;
  double fault_divergence_rad_ = 0.0;
  bool has_target_ = false;
  /// A reset or engage came while the set-point was still stopping: seed once it is at rest.
  bool seed_when_at_rest_ = false;
  std::int64_t last_command_mono_ns_ = 0;
  std::int64_t last_update_mono_ns_ = 0;
  bool updated_once_ = false;
  double last_dt_s_ = 0.0;
  double max_dt_s_;
  ik::SolveResult last_solve_;
  std::uint64_t velocity_limited_cycles_ = 0;
  std::uint64_t acceleration_limited_cycles_ = 0;
  std::uint64_t refused_jumps_ = 0;
  std::uint64_t unsafe_commands_ = 0;
  std::uint64_t timeouts_ = 0;
  std::uint64_t faults_ = 0;
};

}  // namespace teleop::slave
