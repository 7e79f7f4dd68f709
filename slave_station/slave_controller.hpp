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
  kHolding,   ///< engaged, but the command stream stopped: holds until commands resume near the EE
  kEstopped,  ///< emergency stop latched until reset
};

const char* toString(SlaveState state);

/// What happened to a command handed to onCommand().
enum class CommandOutcome {
  kFollowed,    ///< becomes the target
  kIgnored,     ///< not engaged (idle, e-stopped, or the mapper is clutched out)
  kRefusedJump, ///< armed or holding and the target is farther than max_resume_jump_m from the EE
};

/// The slave station's decisions, free of I/O and DDS: the state machine, the IK toward the
/// commanded pose, and the safety limits on what goes to the driver. Everything it hands out
/// is finite, inside the position limits, and no faster than the velocity limits, whatever
/// commands arrive. Per-cycle calls are real-time safe.
class SlaveController {
 public:
  /// Throws std::invalid_argument for bad IK parameters (set-up only).
  SlaveController(const kin::ChainModel& model, const config::SlaveStationConfig& config, const kin::JointVector& q0);

  void engage();
  void disengage();
  void estop();
  void reset();

  /// A validated command (the station has checked finiteness, sequence and age).
  CommandOutcome onCommand(const kin::Transform& base_T_target, bool mapper_engaged, std::int64_t now_ns);

  /// One control cycle of length dt [s] at now_ns: timeout check, IK, limits. Writes the
  /// set-point for the driver into q_setpoint.
  void update(std::int64_t now_ns, double dt, kin::JointVector& q_setpoint);

  SlaveState state() const { return state_; }
  const ik::SolveResult& lastSolve() const { return last_solve_; }
  /// Set-point EE pose (slave base frame), the pose the arm is driven to.
  const kin::Transform& setpointPose() const { return data_.base_T_ee(); }
  const kin::Transform& target() const { return base_T_target_; }
  /// Cycles in which the velocity limit cut the IK step.
  std::uint64_t velocityLimitedCycles() const { return velocity_limited_cycles_; }
  std::uint64_t refusedJumps() const { return refused_jumps_; }
  std::uint64_t timeouts() const { return timeouts_; }

 private:
  void holdHere();

  const kin::ChainModel& model_;
  config::SlaveStationConfig config_;
  ik::SlaveIk ik_;
  kin::ChainData data_;
  kin::JointVector q_setpoint_;
  kin::JointVector q_ik_;
  kin::JointVector velocity_max_;
  kin::Transform base_T_target_ = kin::Transform::Identity();
  SlaveState state_ = SlaveState::kIdle;
  bool has_target_ = false;
  std::int64_t last_command_ns_ = 0;
  ik::SolveResult last_solve_;
  std::uint64_t velocity_limited_cycles_ = 0;
  std::uint64_t refused_jumps_ = 0;
  std::uint64_t timeouts_ = 0;
};

}  // namespace teleop::slave
