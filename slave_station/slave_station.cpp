#include "slave_station.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "kinematic_slave_driver.hpp"
#include "sim_slave_driver.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/station/operator_command_filter.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::slave {
namespace {

msg::StationState stationState(SlaveState state) {
  switch (state) {
    case SlaveState::kIdle: return msg::STATION_IDLE;
    case SlaveState::kArmed:
    case SlaveState::kHolding: return msg::STATION_HOLDING;
    case SlaveState::kEngaged: return msg::STATION_ENGAGED;
    case SlaveState::kEstopped: return msg::STATION_ESTOPPED;
  }
  return msg::STATION_FAULT;
}

msg::SolverStatus solverStatus(ik::SolveStatus status) {
  switch (status) {
    case ik::SolveStatus::kConverged: return msg::SOLVER_CONVERGED;
    case ik::SolveStatus::kDegraded: return msg::SOLVER_DEGRADED;
    case ik::SolveStatus::kNotConverged: return msg::SOLVER_NOT_CONVERGED;
    case ik::SolveStatus::kAtJointLimit: return msg::SOLVER_AT_JOINT_LIMIT;
  }
  return msg::SOLVER_NONE;
}

}  // namespace

SlaveStation::SlaveStation(const config::DeploymentConfig& deployment, const config::SlaveStationConfig& slave_config,
                           const transport::TransportConfig& transport_config, const std::string& station_name)
    : name_(station_name),
      config_(slave_config),
      robot_(config::loadRobotConfig(deployment.slave_robot_file)),
      driver_(slave_config.driver == "kinematic"
                  ? std::unique_ptr<SlaveDriver>(std::make_unique<KinematicSlaveDriver>(robot_.initial_q))
                  : std::make_unique<SimSlaveDriver>(robot_.model, robot_.initial_q, slave_config.time_constant_s)),
      controller_(robot_.model, slave_config, robot_.initial_q),
      measured_data_(robot_.model),
      participant_(transport_config),
      command_sub_(participant_, transport::topics::kSlaveCartesianCommand),
      operator_sub_(participant_, transport::topics::kOperatorCommand),
      joint_pub_(participant_, transport::topics::kSlaveJointState),
      status_pub_(participant_, station_name, slave_config.status_rate_hz),
      command_guard_(static_cast<std::int64_t>(slave_config.max_command_age_s * 1e9)),
      q_setpoint_(robot_.initial_q),
      q_measured_(robot_.initial_q),
      qdot_measured_(kin::JointVector::Zero(robot_.initial_q.size())),
      started_ns_(transport::wallClockNs()) {
  joint_msg_.station_id(name_);
  spdlog::info("slave '{}': robot '{}' ({} joints), IK {} (damping {}), {} Hz, command timeout {} s, domain {}, prefix '{}'",
               name_, robot_.model.name(), robot_.model.jointCount(), ik::toString(config_.ik.method),
               config_.ik.damping, config_.rate_hz, config_.command_timeout_s, participant_.config().domain_id,
               participant_.config().topic_prefix);
}

SlaveStation::~SlaveStation() = default;

void SlaveStation::handleOperatorCommands() {
  while (operator_sub_.take(operator_msg_)) {
    if (!station::isForStation(operator_msg_, name_, started_ns_)) continue;
    switch (operator_msg_.kind()) {
      case msg::OPERATOR_ENGAGE: controller_.engage(); break;
      case msg::OPERATOR_DISENGAGE: controller_.disengage(); break;
      case msg::OPERATOR_ESTOP: controller_.estop(); break;
      case msg::OPERATOR_RESET: controller_.reset(); break;
      case msg::OPERATOR_SET_SCALE: break;  // scaling is the mapper's
    }
  }
}

void SlaveStation::handleCartesianCommand(std::int64_t now_ns) {
  if (!command_sub_.take(command_msg_)) return;
  kin::Transform base_T_target;
  kin::Twist twist;
  const bool valid = station::commandFromMessage(command_msg_, base_T_target, twist);
  const station::SampleVerdict verdict =
      command_guard_.check(command_msg_.sequence_number(), command_msg_.source_time_ns(),
                           command_msg_.publish_time_ns(), now_ns, valid);
  if (!station::isAccepted(verdict)) return;
  if (controller_.onCommand(base_T_target, command_msg_.engaged(), now_ns) == CommandOutcome::kFollowed) {
    last_source_time_ns_ = command_msg_.source_time_ns();
  }
}

void SlaveStation::publishJointState(std::int64_t now_ns) {
  joint_msg_.sequence_number(++joint_sequence_);
  joint_msg_.source_time_ns(last_source_time_ns_);
  joint_msg_.publish_time_ns(now_ns);
  station::toMessage(q_measured_, &qdot_measured_, joint_msg_);
  if (!joint_pub_.write(joint_msg_)) ++joint_write_failures_;
}

void SlaveStation::publishStatus(std::int64_t now_ns, bool force) {
  msg::StationStatus& status = status_pub_.status();
  status.state(stationState(controller_.state()));
  const ik::SolveResult& solve = controller_.lastSolve();
  status.solver_status(controller_.state() == SlaveState::kEngaged ? solverStatus(solve.status) : msg::SOLVER_NONE);
  status.residual(solve.residual);
  status.min_singular_value(solve.min_singular_value);
  kin::forwardKinematics(robot_.model, q_measured_, measured_data_);
  status.tracking_error_m((controller_.target().translation() - measured_data_.base_T_ee().translation()).norm());
  status_pub_.setStream(command_guard_);
  if (force) {
    status_pub_.setMessage(std::string("state ") + toString(controller_.state()) + ", refused jumps " +
                           std::to_string(controller_.refusedJumps()) + ", timeouts " +
                           std::to_string(controller_.timeouts()));
  }
  if (status_pub_.publishIfDue(now_ns, force)) command_guard_.resetMaxima();
}

int SlaveStation::run() {
  // A cycle runs as soon as a command arrives (no waiting for a tick: lower latency), or when a
  // period has passed without one (the watchdog tick that holds and times out).
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  constexpr auto kShutdownPoll = std::chrono::milliseconds(50);
  auto last_cycle = Clock::now();
  bool last_cycle_had_command = false;
  std::uint64_t cycles = 0;
  publishStatus(transport::wallClockNs(), true);
  while (!station::ShutdownSignal::requested()) {
    // While commands stream in, the watchdog waits half a period longer, so that a command a
    // little late does not get an extra cycle (and joint-state sample) just before it.
    const auto next_tick = last_cycle + (last_cycle_had_command ? period + period / 2 : period);
    const bool arrived = command_sub_.waitUntil(std::min(next_tick, Clock::now() + kShutdownPoll));
    const auto now = Clock::now();
    if (!arrived && now < next_tick) continue;
    // dt is the real time since the last cycle, bounded so a stall cannot make one huge step.
    const double dt = std::clamp(std::chrono::duration<double>(now - last_cycle).count(), 1e-4,
                                 2.0 * std::chrono::duration<double>(period).count());
    last_cycle = now;
    ++cycles;
    const std::int64_t now_ns = transport::wallClockNs();
    handleOperatorCommands();
    last_cycle_had_command = arrived;
    handleCartesianCommand(now_ns);
    controller_.update(now_ns, dt, q_setpoint_);
    driver_->command(q_setpoint_, dt);
    driver_->read(q_measured_, qdot_measured_);
    // Stamped once the driver has the cycle's command: e2e latency (master sample -> command
    // applied) then includes this cycle's IK and driver step.
    publishJointState(transport::wallClockNs());
    const bool changed = controller_.state() != reported_state_;
    if (changed) {
      spdlog::info("slave '{}': {} -> {}", name_, toString(reported_state_), toString(controller_.state()));
      reported_state_ = controller_.state();
    }
    publishStatus(now_ns, changed);
  }
  const station::StreamCounters& counters = command_guard_.counters();
  spdlog::info("slave '{}': stopped after {} cycles; commands received {}, accepted {}, rejected {}, "
               "stale {}; refused jumps {}, timeouts {}, velocity-limited cycles {}, joint-state write failures {}",
               name_, cycles, counters.received, counters.accepted, counters.rejected,
               counters.stale, controller_.refusedJumps(), controller_.timeouts(), controller_.velocityLimitedCycles(),
               joint_write_failures_);
  return 0;
}

}  // namespace teleop::slave
