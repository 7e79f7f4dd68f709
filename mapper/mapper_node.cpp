#include "mapper_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include "teleop/config/duration.hpp"
#include "teleop/mapping/force_mapping.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/transport/monotonic_clock.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::mapper {
namespace {

// The mapper wakes on each master sample; without one it still wakes this often to serve the
// operator commands, the slave's state and the shutdown flag.
constexpr auto kIdleWake = std::chrono::milliseconds(5);

station::StreamGuardParams guardParams(const config::MapperConfig& config,
                                       std::chrono::nanoseconds writer_silence) {
  return {config.max_sample_age.count(), config.max_clock_skew.count(), writer_silence.count()};
}

// Two endpoints of one participant share the 12-byte GUID prefix.
bool sameParticipant(const std::array<std::uint8_t, 16>& a, const std::array<std::uint8_t, 16>& b) {
  return std::memcmp(a.data(), b.data(), 12) == 0;
}

}  // namespace

MapperNode::MapperNode(const config::MapperConfig& mapper_config, const config::RobotConfig& master_robot,
                       const config::RobotConfig& slave_robot,
                       const transport::TransportConfig& transport_config, const std::string& station_name,
                       const std::string& state_dir)
    : name_(station_name),
      config_(mapper_config),
      master_robot_(master_robot),
      slave_robot_(slave_robot),
      core_(master_robot_.model, slave_robot_.model, mapper_config),
      participant_(transport_config),
      // Commands from before this start are the console's history (transient local): the
      // operator's engage is still in force, a scale still applies, a reset still clears.
      operator_(participant_, state_dir, station_name,
                {std::numeric_limits<std::int64_t>::min(), /*disengage_from_any_station=*/true,
                 mapper_config.max_clock_skew.count()}),
      master_sub_(participant_, transport::topics::kMasterJointState),
      slave_sub_(participant_, transport::topics::kSlaveJointState),
      // Only the configured slave's Status partition: on a secured deployment only that station's
      // certificate may write there, so it names the one participant the mapper follows.
      status_sub_(participant_, transport::topics::kStatus,
                  transport::StatusOfStation{mapper_config.slave_name}),
      command_pub_(participant_, transport::topics::kSlaveCartesianCommand),
      status_pub_(participant_, station_name, mapper_config.status_rate_hz),
      master_guard_(guardParams(mapper_config, mapper_config.master_timeout)),
      slave_guard_(guardParams(mapper_config, mapper_config.slave_state_max_age)),
      wrench_guard_({mapper_config.force_feedback.max_age.count(), mapper_config.max_clock_skew.count(),
                     mapper_config.force_feedback.max_age.count()}),
      q_master_(master_robot_.initial_q),
      q_slave_(slave_robot_.initial_q),
      time_origin_ns_(transport::wallClockNs()) {
  if (operator_.latchedAtStart()) spdlog::warn("mapper '{}': {}", name_, operator_.startLatchNote());
  if (config_.force_feedback.enabled) {
    wrench_sub_.emplace(participant_, transport::topics::kSlaveWrench);
    force_pub_.emplace(participant_, transport::topics::kMasterForce);
    spdlog::info("mapper '{}': force feedback on: slave wrench -> master force, scale {} N/N", name_,
                 config_.force_feedback.force_scale);
  }
  spdlog::info(
      "mapper '{}': master '{}' -> slave '{}', scale C = {} (translation), {} (rotation), "
      "domain {}, prefix '{}'",
      name_, master_robot_.model.name(), slave_robot_.model.name(), config_.mapping.scale_translation,
      config_.mapping.scale_rotation, participant_.config().domain_id, participant_.config().topic_prefix);
}

MapperNode::~MapperNode() { reception_.stop(); }

station::CommandReply MapperNode::onCommand(const msg::OperatorCommand& command) {
  switch (command.kind()) {
    case msg::OPERATOR_ENGAGE:
      if (core_.estopped()) return {msg::COMMAND_REFUSED, "e-stopped: RESET first"};
      core_.engage();
      return {};
    // E-stop and disengage end the operator's engage whichever station they name: the mapper
    // commands the slave only while the operator wants it to (OperatorChannel::Options).
    case msg::OPERATOR_DISENGAGE:
      core_.disengage();
      return {};
    case msg::OPERATOR_SET_SCALE:
      if (core_.setScale(command.translation_scale(), command.rotation_scale())) {
        spdlog::info("mapper '{}': scale set to {} / {}", name_, command.translation_scale(),
                     command.rotation_scale());
        return {};
      }
      spdlog::warn("mapper '{}': set_scale {} / {} refused: outside [{}, {}]", name_,
                   command.translation_scale(), command.rotation_scale(), mapping::kScaleMin,
                   mapping::kScaleMax);
      return {msg::COMMAND_REFUSED, "scale outside its range"};
    case msg::OPERATOR_RESET:
    case msg::OPERATOR_ESTOP:
      break;  // OperatorChannel calls onReset / onEstop
  }
  return {msg::COMMAND_NO_EFFECT, ""};
}

void MapperNode::handleSlaveJointState(std::int64_t now_wall_ns) {
  while (slave_sub_.take(slave_msg_, slave_origin_)) {
    // Joint states count only from the participant of the configured slave (its Status writer):
    // another slave-role identity of the PKI cannot become the mapper's anchor.
    if (!slave_participant_ || !sameParticipant(slave_origin_.writer_guid, *slave_participant_)) {
      ++foreign_slave_state_;
      continue;
    }
    const bool valid = station::jointsFromMessage(slave_msg_, slave_robot_.model.jointCount(), q_slave_);
    // Slave samples carry the source time of the command they follow (0 before any): judge
    // their age by publish time.
    if (!station::isAccepted(slave_guard_.check(
            {slave_msg_.sequence_number(), slave_msg_.publish_time_ns(), slave_msg_.publish_time_ns()},
            slave_origin_, now_wall_ns, valid))) {
      continue;
    }
    core_.onSlaveSample(q_slave_, slave_origin_.arrival_mono_ns);
    slave_state_mono_ns_ = slave_origin_.arrival_mono_ns;
  }
}

void MapperNode::handleSlaveStatus(std::int64_t now_mono_ns) {
  while (status_sub_.take(slave_status_msg_, status_origin_)) {
    if (slave_status_msg_.station_name().to_string() != config_.slave_name) {
      ++foreign_status_;
      continue;
    }
    // The slave is the participant writing its Status. Another one takes its place only once the
    // pinned one's joint states have stopped (a restarted slave); until then it is counted.
    if (!slave_participant_ || !sameParticipant(status_origin_.writer_guid, *slave_participant_)) {
      const bool pinned_silent =
          !slave_participant_ || now_mono_ns - slave_state_mono_ns_ > config_.slave_state_max_age.count();
      if (!pinned_silent) {
        ++foreign_status_;
        continue;
      }
      slave_participant_ = status_origin_.writer_guid;
      slave_state_mono_ns_ = now_mono_ns;
      spdlog::info("mapper '{}': follows slave '{}' (participant {})", name_, config_.slave_name,
                   transport::toString(status_origin_.writer_guid).substr(0, 35));
    }
    if (slave_status_msg_.state() == msg::STATION_HOLDING) core_.onSlaveHolding();
  }
}

void MapperNode::handleSlaveWrench(std::int64_t now_wall_ns) {
  while (wrench_sub_->take(wrench_msg_, wrench_origin_)) {
    // As the joint states: only the configured slave's participant (another slave-role identity
    // cannot push the operator's hand).
    if (!slave_participant_ || !sameParticipant(wrench_origin_.writer_guid, *slave_participant_)) {
      ++foreign_wrench_;
      continue;
    }
    Eigen::Vector3d force_slave, torque_slave;
    const bool valid = station::wrenchFromMessage(wrench_msg_, force_slave, torque_slave);
    // Judged by the measurement's time: an old contact force is as wrong as an old pose.
    if (!station::isAccepted(wrench_guard_.check(
            {wrench_msg_.sequence_number(), wrench_msg_.measured_time_ns(), wrench_msg_.publish_time_ns()},
            wrench_origin_, now_wall_ns, valid))) {
      continue;
    }
    // The operator feels the slave only while the slave follows the operator.
    if (!core_.engaged()) continue;
    const double scale = config_.force_feedback.force_scale;
    force_msg_.sequence_number(++force_sequence_);
    force_msg_.source_time_ns(wrench_msg_.source_time_ns());
    force_msg_.measured_time_ns(wrench_msg_.measured_time_ns());
    force_msg_.publish_time_ns(std::max(now_wall_ns, wrench_msg_.measured_time_ns()));
    station::toMessage(mapping::toMasterFrame(force_slave, core_.mappingParams(), scale), force_msg_.force());
    station::toMessage(mapping::toMasterFrame(torque_slave, core_.mappingParams(), scale),
                       force_msg_.torque());
    force_msg_.energy_in_j(std::isfinite(wrench_msg_.energy_in_j()) ? wrench_msg_.energy_in_j() : 0.0);
    // The master books its port's power in the slave's units: the motion is scaled by C, the force by
    // `scale`.
    force_msg_.power_scale(scale > 0.0 ? core_.mappingParams().scale_translation / scale : 0.0);
    if (!force_pub_->write(force_msg_)) ++write_failures_;
  }
}

void MapperNode::handleMasterJointState(std::int64_t now_wall_ns) {
  while (master_sub_.take(master_msg_, master_origin_)) {
    const bool valid = station::jointsFromMessage(master_msg_, master_robot_.model.jointCount(), q_master_);
    const station::SampleVerdict verdict = master_guard_.check(
        {master_msg_.sequence_number(), master_msg_.source_time_ns(), master_msg_.publish_time_ns()},
        master_origin_, now_wall_ns, valid);
    if (!station::isAccepted(verdict)) continue;
    // Passed on to the slave's passivity controller as it came (a non-finite one as none).
    master_energy_in_ = std::isfinite(master_msg_.energy_in_j()) ? master_msg_.energy_in_j() : 0.0;
    const double time_s = config::secondsBetween(time_origin_ns_, master_msg_.source_time_ns());
    mapping::MappingOutput output;
    const MasterOutcome outcome = core_.onMasterSample(q_master_, time_s, master_origin_.arrival_mono_ns,
                                                       verdict == station::SampleVerdict::kNewWriter, output);
    if (outcome == MasterOutcome::kCommand) publishCommand(output, master_msg_.source_time_ns(), now_wall_ns);
  }
}

void MapperNode::publishCommand(const mapping::MappingOutput& output, std::int64_t source_time_ns,
                                std::int64_t now_wall_ns) {
  command_msg_.sequence_number(++command_sequence_);
  command_msg_.source_time_ns(source_time_ns);
  // A command is never stamped before the sample it derives from.
  command_msg_.publish_time_ns(std::max(now_wall_ns, source_time_ns));
  station::toMessage(output.slave_base_T_target, command_msg_.base_T_target());
  for (int i = 0; i < 6; ++i) command_msg_.twist()[static_cast<size_t>(i)] = output.twist_slave_base[i];
  command_msg_.engaged(output.movesSlave());
  command_msg_.master_energy_in_j(master_energy_in_);
  if (!command_pub_.write(command_msg_)) ++write_failures_;
}

void MapperNode::publishStatus(std::int64_t now_wall_ns, bool force) {
  if (!force && !status_pub_.due(now_wall_ns)) return;  // filled at the status rate, not per cycle
  msg::StationStatus& status = status_pub_.status();
  status.state(core_.estopped()  ? msg::STATION_ESTOPPED
               : core_.engaged() ? msg::STATION_ENGAGED
                                 : msg::STATION_IDLE);
  status_pub_.setStream(master_guard_);
  operator_.fillStatus(status);
  status.unsafe_count(core_.rejectedJumps() + core_.refusedScales());
  status.feedback_count(slave_guard_.counters().received);
  status.dropped_count(operator_.overwrittenCount());
  status.foreign_writer_count(master_guard_.counters().second_writer + slave_guard_.counters().second_writer +
                              wrench_guard_.counters().second_writer + foreign_status_ +
                              foreign_slave_state_ + foreign_wrench_);
  if (force) {
    std::string message = "anchors " + std::to_string(core_.anchors()) + ", master timeouts " +
                          std::to_string(core_.masterTimeouts()) + ", master jumps rejected " +
                          std::to_string(core_.rejectedJumps()) + ", scales refused " +
                          std::to_string(core_.refusedScales());
    if (operator_.persistFailures() > 0) message += ", E-STOP STATE FILE NOT WRITTEN";
    status_pub_.setMessage(message);
  }
  if (status_pub_.publishIfDue(now_wall_ns, force)) master_guard_.resetMaxima();
}

bool MapperNode::onMasterArrival(void* self) {
  auto& node = *static_cast<MapperNode*>(self);
  const std::unique_lock<std::mutex> turn = node.reception_.tryReceptionTurn();
  if (!turn.owns_lock()) return false;  // the loop has the cycle: it takes the sample after it
  node.cycle();
  return true;
}

void MapperNode::cycle() {
  const std::int64_t now_wall_ns = transport::wallClockNs();
  operator_.poll(*this, now_wall_ns);
  handleSlaveJointState(now_wall_ns);
  handleSlaveStatus(transport::monotonicNs());
  if (wrench_sub_) handleSlaveWrench(now_wall_ns);
  handleMasterJointState(now_wall_ns);
  core_.tick(transport::monotonicNs());
  if (core_.masterTimedOut() != reported_timeout_) {
    reported_timeout_ = core_.masterTimedOut();
    if (reported_timeout_) {
      spdlog::warn("mapper '{}': no master sample for {} s, commands stopped", name_,
                   config::toSeconds(config_.master_timeout));
    }
  }
  const bool changed =
      core_.engaged() != was_engaged_ || core_.estopped() != was_estopped_ || operator_.takeReplied();
  if (core_.engaged() != was_engaged_) {
    if (core_.engaged()) {
      const auto p = core_.lastTarget().translation();
      spdlog::info("mapper '{}': engaged, anchored at slave EE ({:.4f}, {:.4f}, {:.4f})", name_, p.x(), p.y(),
                   p.z());
    } else {
      spdlog::info("mapper '{}': disengaged", name_);
    }
  }
  was_engaged_ = core_.engaged();
  was_estopped_ = core_.estopped();
  publishStatus(now_wall_ns, changed);
}

int MapperNode::run() {
  std::unique_lock<std::mutex> turn = reception_.loopTurn();
  // An e-stop latched before this start is in force before the first report says anything.
  operator_.poll(*this, transport::wallClockNs());
  was_estopped_ = core_.estopped();
  publishStatus(transport::wallClockNs(), true);
  if (config_.cycle_on_reception) master_sub_.setArrivalCycle(&MapperNode::onMasterArrival, this);
  while (!stop_.requested()) {
    turn.unlock();
    // Master samples are mostly handled where they arrive; this wakes for the ones the
    // reception thread left, and every kIdleWake for the rest of the cycle.
    master_sub_.waitUntil(std::chrono::steady_clock::now() + kIdleWake);
    turn.lock();
    cycle();
  }
  turn.unlock();
  reception_.stop();
  const station::StreamCounters& counters = master_guard_.counters();
  spdlog::info(
      "mapper '{}': stopped; master samples received {}, accepted {}, rejected {}, stale {}, future {}, "
      "second writer {}, writer changes {}, jumps rejected {}; commands published {}, write failures {}, "
      "anchors {}, master timeouts {}, foreign slave status {}, slave joint states not from the slave {}, "
      "slave wrenches not from the slave {}, operator commands dropped {}",
      name_, counters.received, counters.accepted, counters.rejected, counters.stale, counters.future,
      counters.second_writer, counters.writer_changes, core_.rejectedJumps(), command_sequence_,
      write_failures_, core_.anchors(), core_.masterTimeouts(), foreign_status_, foreign_slave_state_,
      foreign_wrench_, operator_.overwrittenCount());
  return 0;
}

}  // namespace teleop::mapper
