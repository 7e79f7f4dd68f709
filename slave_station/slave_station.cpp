#include "slave_station.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "bound_warnings.hpp"
#include "teleop/bilateral/ee_wrench.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::slave {
namespace {

msg::StationState stationState(SlaveState state) {
  switch (state) {
    case SlaveState::kIdle:
      return msg::STATION_IDLE;
    case SlaveState::kArmed:
    case SlaveState::kHolding:
      return msg::STATION_HOLDING;
    case SlaveState::kEngaged:
      return msg::STATION_ENGAGED;
    case SlaveState::kEstopped:
      return msg::STATION_ESTOPPED;
    case SlaveState::kFaulted:
      return msg::STATION_FAULT;
  }
  return msg::STATION_FAULT;
}

msg::SolverStatus solverStatus(ik::SolveStatus status) {
  switch (status) {
    case ik::SolveStatus::kConverged:
      return msg::SOLVER_CONVERGED;
    case ik::SolveStatus::kDegraded:
      return msg::SOLVER_DEGRADED;
    case ik::SolveStatus::kNotConverged:
      return msg::SOLVER_NOT_CONVERGED;
    case ik::SolveStatus::kAtJointLimit:
      return msg::SOLVER_AT_JOINT_LIMIT;
  }
  return msg::SOLVER_NONE;
}

// Where the set-point starts: the arm's joints, never a pose of the robot file.
kin::JointVector measuredJoints(SlaveDriver& driver, int joint_count) {
  kin::JointVector q(joint_count), qdot(joint_count);
  if (!driver.read(q, qdot))
    throw std::runtime_error("the slave driver's first read failed: " + driver.faultText());
  return q;
}

std::string degreesText(const kin::JointVector& q) {
  std::string text;
  for (Eigen::Index j = 0; j < q.size(); ++j)
    text += (j ? ", " : "") + fmt::format("{:.3g}", q[j] * 180.0 / M_PI);
  return "[" + text + "]";
}

}  // namespace

SlaveStation::SlaveStation(const config::SlaveStationConfig& slave_config, const config::RobotConfig& robot,
                           std::unique_ptr<SlaveDriver> driver,
                           const transport::TransportConfig& transport_config,
                           const std::string& station_name, const std::string& state_dir)
    : name_(station_name),
      config_(slave_config),
      robot_(robot),
      driver_(std::move(driver)),
      // The set-point starts where the arm is, never at a pose of the robot file.
      q_measured_(measuredJoints(*driver_, robot_.model.jointCount())),
      controller_(robot_.model, slave_config, q_measured_),
      measured_data_(robot_.model),
      participant_(transport_config),
      started_wall_ns_(transport::wallClockNs()),
      command_sub_(participant_, transport::topics::kSlaveCartesianCommand),
      operator_(participant_, state_dir, station_name,
                {started_wall_ns_, false, slave_config.max_clock_skew.count()}),
      joint_pub_(participant_, transport::topics::kSlaveJointState),
      status_pub_(participant_, station_name, slave_config.status_rate_hz),
      command_guard_(station::StreamGuardParams{slave_config.max_command_age.count(),
                                                slave_config.max_clock_skew.count(),
                                                slave_config.command_timeout.count()}),
      q_setpoint_(q_measured_),
      qdot_measured_(kin::JointVector::Zero(q_measured_.size())),
      effort_measured_(kin::JointVector::Zero(q_measured_.size())),
      jacobian_measured_(6, q_measured_.size()),
      slave_port_(slave_config.force_feedback.passivityParams()),
      max_yield_speed_(0.5 * slave_config.max_ee_speed_m_s),
      period_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / slave_config.rate_hz))),
      ceiling_(slave_config.max_cycle_rate_hz, slave_config.max_cycle_burst) {
  joint_msg_.station_id(name_);
  if (config_.force_feedback.enabled) {
    wrench_pub_.emplace(participant_, transport::topics::kSlaveWrench);
    spdlog::info(
        "slave '{}': force feedback on: the EE contact wrench from the driver's joint efforts, every cycle",
        name_);
  }
  if (!config_.sim_contact.empty())
    spdlog::info("slave '{}': the simulated arm's world has {} wall(s)", name_, config_.sim_contact.size());
  if (operator_.latchedAtStart()) spdlog::warn("slave '{}': {}", name_, operator_.startLatchNote());
  spdlog::info(
      "slave '{}': robot '{}' ({} joints), IK {} (damping {}), {} Hz, command timeout {} s, domain {}, "
      "prefix '{}'",
      name_, robot_.model.name(), robot_.model.jointCount(), ik::toString(config_.ik.method),
      config_.ik.damping, config_.rate_hz, config::toSeconds(config_.command_timeout),
      participant_.config().domain_id, participant_.config().topic_prefix);
  spdlog::info("slave '{}': set-point starts at the measured joints {} deg (driver {})", name_,
               degreesText(q_measured_), config_.driver);
  if (!config_.sim_start_q.empty()) {
    spdlog::warn(
        "slave '{}': the simulated arm starts at slave_station.sim_start_deg, not the robot file's "
        "initial_deg "
        "(test use)",
        name_);
  }
  if (config_.sim_jam_joint > 0) {
    spdlog::warn(
        "slave '{}': the simulated arm's joint {} jams {} s after it first moves "
        "(slave_station.sim_jam_joint: "
        "test use)",
        name_, config_.sim_jam_joint, config_.sim_jam_after_s);
  }
  for (const std::string& warning : looseBoundWarnings(config_))
    spdlog::warn("slave '{}': {}", name_, warning);
}

SlaveStation::~SlaveStation() { reception_.stop(); }

station::CommandReply SlaveStation::onCommand(const msg::OperatorCommand& command) {
  switch (command.kind()) {
    case msg::OPERATOR_ENGAGE:
      // A fault is latched: the operator must look and RESET before anything moves again.
      if (controller_.state() == SlaveState::kFaulted) return {msg::COMMAND_REFUSED, "faulted: RESET first"};
      controller_.engage(q_measured_);
      break;
    case msg::OPERATOR_DISENGAGE:
      controller_.disengage();
      break;
    case msg::OPERATOR_RESET:
    case msg::OPERATOR_ESTOP:
      break;  // OperatorChannel calls onReset / onEstop
    case msg::OPERATOR_SET_SCALE:
      break;  // scaling is the mapper's
  }
  return {};
}

bool SlaveStation::handleCartesianCommands(std::int64_t now_wall_ns) {
  bool have_command = false;
  bool mapper_engaged = false;
  std::int64_t source_time_ns = 0;
  std::int64_t arrival_mono_ns = 0;
  kin::Transform base_T_target;
  kin::Twist twist;
  while (command_sub_.take(command_msg_, command_origin_)) {
    kin::Transform sample_T_target;
    const bool valid = station::commandFromMessage(command_msg_, sample_T_target, twist);
    const station::SampleVerdict verdict = command_guard_.check(
        {command_msg_.sequence_number(), command_msg_.source_time_ns(), command_msg_.publish_time_ns()},
        command_origin_, now_wall_ns, valid);
    if (!station::isAccepted(verdict)) continue;
    if (verdict == station::SampleVerdict::kNewWriter) {
      controller_.onWriterChange();
      // A new mapper's (or master's) energies count from their start: the port starts again.
      slave_port_ = bilateral::PassivityPort(config_.force_feedback.passivityParams());
    }
    // Commands that arrived together are coalesced: the newest wins; the speed bounds judge the
    // whole step from the previous target.
    have_command = true;
    base_T_target = sample_T_target;
    mapper_engaged = command_msg_.engaged();
    source_time_ns = command_msg_.source_time_ns();
    if (std::isfinite(command_msg_.master_energy_in_j()))
      master_energy_in_ = command_msg_.master_energy_in_j();
    arrival_mono_ns = command_origin_.arrival_mono_ns;
  }
  // The passivity controller's yield (zero without force feedback): every bound judges the target with it.
  base_T_target.translation() += yield_offset_;
  if (have_command &&
      controller_.onCommand(base_T_target, mapper_engaged, arrival_mono_ns) == CommandOutcome::kFollowed) {
    last_source_time_ns_ = source_time_ns;
  }
  return have_command;
}

void SlaveStation::publishJointState(std::int64_t now_wall_ns) {
  joint_msg_.sequence_number(++joint_sequence_);
  joint_msg_.source_time_ns(std::min(last_source_time_ns_, now_wall_ns));
  joint_msg_.publish_time_ns(now_wall_ns);
  station::toMessage(q_measured_, &qdot_measured_, joint_msg_);
  if (!joint_pub_.write(joint_msg_)) ++joint_write_failures_;
}

void SlaveStation::publishWrench(std::int64_t now_wall_ns) {
  bilateral::EeWrench wrench;
  kin::forwardKinematics(robot_.model, q_measured_, measured_data_);
  kin::jacobianBase(robot_.model, measured_data_, jacobian_measured_);
  // An arm without effort sensing reports none: a zero wrench says "no contact known".
  if (driver_->effort(effort_measured_))
    bilateral::wrenchFromJointEfforts(jacobian_measured_, effort_measured_, wrench);
  const double dt = controller_.lastDt();
  if (controller_.state() == SlaveState::kEngaged && dt > 0.0) {
    // The port's velocity is the arm's measured EE velocity less the controller's own yield of the
    // last cycle (the part of the motion the channel caused): the commanded velocity would book a
    // lagging arm's bounce as energy the wall gave back, the measured one alone would book the
    // yield itself as such. Drift compensation: the return toward the master's path is part of
    // the velocity the port puts out, so the controller admits it only while the channel stays
    // passive.
    const Eigen::Vector3d v_channel = jacobian_measured_.topRows<3>() * qdot_measured_ - yield_velocity_;
    const Eigen::Vector3d wanted = v_channel - config_.force_feedback.drift_gain * yield_offset_;
    const Eigen::Vector3d passed = slave_port_.passVelocity(wanted, wrench.force, master_energy_in_, dt);
    Eigen::Vector3d yield = passed - v_channel;
    if (yield.norm() > max_yield_speed_) yield *= max_yield_speed_ / yield.norm();
    yield_velocity_ = yield;
    yield_offset_ += yield * dt;
  } else {
    yield_offset_.setZero();  // not following: the next anchor is at the slave's pose
    yield_velocity_.setZero();
  }
  wrench_msg_.sequence_number(++wrench_sequence_);
  wrench_msg_.source_time_ns(std::min(last_source_time_ns_, now_wall_ns));
  wrench_msg_.measured_time_ns(now_wall_ns);
  wrench_msg_.publish_time_ns(now_wall_ns);
  station::toMessage(wrench.force, wrench_msg_.force());
  station::toMessage(wrench.torque, wrench_msg_.torque());
  wrench_msg_.energy_in_j(slave_port_.energyIn());
  wrench_msg_.power_scale(0.0);
  if (!wrench_pub_->write(wrench_msg_)) ++wrench_write_failures_;
}

void SlaveStation::publishStatus(std::int64_t now_wall_ns, bool force) {
  if (!force && !status_pub_.due(now_wall_ns)) return;  // filled at the status rate, not per cycle
  msg::StationStatus& status = status_pub_.status();
  status.state(stationState(controller_.state()));
  const ik::SolveResult& solve = controller_.lastSolve();
  status.solver_status(controller_.state() == SlaveState::kEngaged ? solverStatus(solve.status)
                                                                   : msg::SOLVER_NONE);
  status.residual(solve.residual);
  status.min_singular_value(controller_.minSingularValue());
  kin::forwardKinematics(robot_.model, q_measured_, measured_data_);
  status.tracking_error_m(
      (controller_.target().translation() - measured_data_.base_T_ee().translation()).norm());
  status_pub_.setStream(command_guard_);
  operator_.fillStatus(status);
  status.unsafe_count(controller_.unsafeCommands());
  status.dropped_count(operator_.overwrittenCount());
  status.hold_reason(reasonText());
  if (force) {
    std::string message = std::string("state ") + toString(controller_.state());
    if (reasonText()[0] != '\0') message += " (" + reasonDetail() + ")";
    message += ", refused jumps " + std::to_string(controller_.refusedJumps()) + ", unsafe commands " +
               std::to_string(controller_.unsafeCommands()) + ", timeouts " +
               std::to_string(controller_.timeouts());
    if (operator_.persistFailures() > 0) message += ", E-STOP STATE FILE NOT WRITTEN";
    status_pub_.setMessage(message);
  }
  if (status_pub_.publishIfDue(now_wall_ns, force)) command_guard_.resetMaxima();
}

const char* SlaveStation::reasonText() const {
  switch (controller_.state()) {
    case SlaveState::kHolding:
      return toString(controller_.holdReason());
    case SlaveState::kFaulted:
      return toString(controller_.faultReason());
    default:
      return "";
  }
}

std::string SlaveStation::reasonDetail() const {
  std::string detail = reasonText();
  if (driverFaulted()) detail += ": " + driver_fault_text_;
  if (controller_.state() == SlaveState::kFaulted &&
      controller_.faultReason() == FaultReason::kJointDivergence) {
    const int joint = controller_.faultJoint();
    detail += fmt::format(": {} {:.3f} rad from set-point for {} s",
                          robot_.joint_names[static_cast<std::size_t>(joint)], controller_.faultDivergence(),
                          config::toSeconds(config_.divergence_fault_time));
  }
  return detail;
}

bool SlaveStation::driverFaulted() const {
  return controller_.state() == SlaveState::kFaulted &&
         controller_.faultReason() == FaultReason::kDriverFault;
}

void SlaveStation::onDriverFault() {
  driver_fault_text_ = driver_->faultText();  // the fault path, once: the text for Status and log
  controller_.driverFault();
}

void SlaveStation::onReset() {
  if (driverFaulted()) {
    if (!driver_->recover()) {
      driver_fault_text_ = driver_->faultText();
      spdlog::warn("slave '{}': RESET: the driver does not work again ({}); still faulted", name_,
                   driver_fault_text_);
      return;
    }
    driver_->read(q_measured_, qdot_measured_);
    spdlog::info("slave '{}': RESET: the driver is active again; the set-point starts at {} deg", name_,
                 degreesText(q_measured_));
  }
  controller_.reset(q_measured_);
}

bool SlaveStation::onCommandArrival(void* self) {
  auto& station = *static_cast<SlaveStation*>(self);
  const std::unique_lock<std::mutex> turn = station.reception_.tryReceptionTurn();
  if (!turn.owns_lock()) return false;  // the loop has the cycle: it takes the commands after it
  const auto now = Clock::now();
  // The rate ceiling: beyond its burst, the loop waits it out and coalesces what arrives meanwhile.
  if (!station.ceiling_.allows(now)) return false;
  station.operator_.poll(station);
  // Commands that are all refused are counted but start no cycle (as in the loop).
  if (station.handleCartesianCommands(transport::wallClockNs())) station.runCycle(true);
  return true;
}

void SlaveStation::runCycle(bool had_command) {
  // Timed here, not when the cycle was woken: whatever ran before it (the operator's commands, a
  // preemption) is not squeezed into this step of the set-point (the limiter's dt).
  const auto now = Clock::now();
  last_cycle_ = now;
  ceiling_.consume(now);
  last_cycle_had_command_ = had_command;
  ++cycles_;
  const std::int64_t now_mono_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
  controller_.update(now_mono_ns, q_measured_, q_setpoint_);
  // After a driver fault nothing is written to the arm until a RESET has it working again.
  if (!driverFaulted() &&
      (!driver_->command(q_setpoint_, controller_.lastDt()) || !driver_->read(q_measured_, qdot_measured_))) {
    onDriverFault();
  }
  // Stamped once the driver has the cycle's command: e2e latency (master sample -> command
  // applied) then includes this cycle's IK and driver step.
  const std::int64_t now_wall_ns = transport::wallClockNs();
  publishJointState(now_wall_ns);
  if (wrench_pub_) publishWrench(now_wall_ns);
  const bool changed = controller_.state() != reported_state_;
  if (changed) {
    if (controller_.state() == SlaveState::kFaulted) {
      spdlog::error("slave '{}': {} -> FAULT ({}): stopped; an operator RESET clears it", name_,
                    toString(reported_state_), reasonDetail());
    } else {
      spdlog::info("slave '{}': {} -> {}{}", name_, toString(reported_state_), toString(controller_.state()),
                   reasonText()[0] == '\0' ? std::string() : " (" + reasonDetail() + ")");
    }
    reported_state_ = controller_.state();
  }
  // An acknowledged operator command is reported at once (teleopctl waits for it).
  publishStatus(now_wall_ns, changed || operator_.takeReplied());
}

int SlaveStation::run() {
  // A cycle runs as soon as a command arrives (lower latency than waiting for a tick): on the
  // reception thread that delivered it (onCommandArrival) or, when that thread leaves it, here;
  // but within the rate ceiling (max_cycle_burst cycles back to back, max_cycle_rate_hz on
  // average): commands that arrive faster are coalesced (the newest wins), so a flood cannot
  // multiply the cycles. Without
  // commands a cycle runs every period (the watchdog tick that times out and holds). All of it
  // on the monotonic clock; the wall clock only stamps samples.
  constexpr auto kShutdownPoll = std::chrono::milliseconds(50);
  std::unique_lock<std::mutex> turn = reception_.loopTurn();
  last_cycle_ = Clock::now();
  if (!driver_->read(q_measured_, qdot_measured_)) onDriverFault();
  // An e-stop latched before this start is in force before the first report says anything.
  operator_.poll(*this);
  publishStatus(transport::wallClockNs(), true);
  if (config_.cycle_on_reception) command_sub_.setArrivalCycle(&SlaveStation::onCommandArrival, this);
  while (!stop_.requested()) {
    const auto deadline = std::min(nextTick(), Clock::now() + kShutdownPoll);
    turn.unlock();
    const bool arrived = command_sub_.waitUntil(deadline);
    turn.lock();
    auto now = Clock::now();
    const auto next_tick = nextTick();  // a reception cycle may have run meanwhile
    if (!arrived && now < next_tick) continue;
    const bool early = now < next_tick;
    operator_.poll(*this);
    // An early cycle runs only for an accepted command: samples that are all refused (a second
    // writer's flood, stale or future-dated ones) are counted but start no cycle.
    bool accepted = handleCartesianCommands(transport::wallClockNs());
    if (early && !accepted) continue;
    if (early && !ceiling_.allows(now)) {
      // The rate ceiling: wait (holding the cycle, so the reception thread leaves what arrives
      // meanwhile to this loop), then take that too (the newest wins).
      std::this_thread::sleep_until(ceiling_.earliest());
      now = Clock::now();
      operator_.poll(*this);
      accepted = handleCartesianCommands(transport::wallClockNs()) || accepted;
    }
    runCycle(accepted);
  }
  turn.unlock();
  reception_.stop();
  const station::StreamCounters& counters = command_guard_.counters();
  spdlog::info(
      "slave '{}': stopped after {} cycles; commands received {}, accepted {}, rejected {}, stale {}, "
      "future {}, second writer {}, writer changes {}; refused jumps {}, unsafe commands {}, timeouts {}, "
      "faults {}, velocity-limited cycles {}, acceleration-limited cycles {}, joint-state write failures {}, "
      "operator commands dropped {}",
      name_, cycles_, counters.received, counters.accepted, counters.rejected, counters.stale,
      counters.future, counters.second_writer, counters.writer_changes, controller_.refusedJumps(),
      controller_.unsafeCommands(), controller_.timeouts(), controller_.faults(),
      controller_.velocityLimitedCycles(), controller_.accelerationLimitedCycles(), joint_write_failures_,
      operator_.overwrittenCount());
  if (wrench_pub_) {
    spdlog::info(
        "slave '{}': force feedback: wrenches published {}, write failures {}; "
        "channel energy in {:.4f} J / out {:.4f} J, dissipated {:.4f} J, largest excess not removed {:.4f} J",
        name_, wrench_sequence_, wrench_write_failures_, slave_port_.energyIn(), slave_port_.energyOut(),
        slave_port_.dissipated(), slave_port_.unremoved());
  }
  return 0;
}

}  // namespace teleop::slave
