#include "mapper_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/station/operator_command_filter.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::mapper {
namespace {

// Samples older than this are stale for the mapper. ASSUMPTION: a few master periods.
constexpr std::int64_t kMaxSampleAgeNs = 250'000'000;
// The mapper wakes on each master sample; without one it still wakes this often to serve the
// operator commands, the slave's state and the shutdown flag.
constexpr auto kIdleWake = std::chrono::milliseconds(5);

}  // namespace

MapperNode::MapperNode(const config::DeploymentConfig& deployment, const config::MapperConfig& mapper_config,
                       const transport::TransportConfig& transport_config, const std::string& station_name)
    : name_(station_name),
      config_(mapper_config),
      master_robot_(config::loadRobotConfig(deployment.master_robot_file)),
      slave_robot_(config::loadRobotConfig(deployment.slave_robot_file)),
      master_data_(master_robot_.model),
      slave_data_(slave_robot_.model),
      mapper_(mapper_config.mapping),
      participant_(transport_config),
      master_sub_(participant_, transport::topics::kMasterJointState),
      slave_sub_(participant_, transport::topics::kSlaveJointState),
      operator_sub_(participant_, transport::topics::kOperatorCommand),
      status_sub_(participant_, transport::topics::kStatus),
      command_pub_(participant_, transport::topics::kSlaveCartesianCommand),
      status_pub_(participant_, station_name, mapper_config.status_rate_hz),
      master_guard_(kMaxSampleAgeNs),
      slave_guard_(kMaxSampleAgeNs),
      q_master_(master_robot_.initial_q),
      q_slave_(slave_robot_.initial_q),
      time_origin_ns_(transport::wallClockNs()) {
  spdlog::info("mapper '{}': master '{}' -> slave '{}', scale C = {} (translation), {} (rotation), placement {}, "
               "domain {}, prefix '{}'",
               name_, master_robot_.model.name(), slave_robot_.model.name(), config_.mapping.scale_translation,
               config_.mapping.scale_rotation, config_.placement, participant_.config().domain_id,
               participant_.config().topic_prefix);
}

void MapperNode::tryEngage(double time) {
  if (!have_master_ || !have_slave_) return;  // anchors need both poses
  const bool continue_targets = anchor_source_ == SlaveAnchor::kLastTarget && mapper_.engaged();
  const kin::Transform slave_anchor = continue_targets ? mapper_.lastTarget() : slave_data_.base_T_ee();
  mapping::MappingOutput output;
  if (mapper_.engage(master_data_.base_T_ee(), slave_anchor, time, output) == mapping::MappingStatus::kEngaged) {
    reanchor_pending_ = false;
    ++reanchors_;
    spdlog::info("mapper '{}': engaged, anchored at slave EE ({:.4f}, {:.4f}, {:.4f})", name_,
                 output.slave_base_T_target.translation().x(), output.slave_base_T_target.translation().y(),
                 output.slave_base_T_target.translation().z());
  }
}

void MapperNode::handleOperatorCommands() {
  while (operator_sub_.take(operator_msg_)) {
    if (!station::isForStation(operator_msg_, name_, time_origin_ns_)) continue;
    switch (operator_msg_.kind()) {
      case msg::OPERATOR_ENGAGE:
        engage_requested_ = true;
        reanchor_pending_ = true;
        anchor_source_ = SlaveAnchor::kSlavePose;
        break;
      case msg::OPERATOR_DISENGAGE:
      case msg::OPERATOR_ESTOP:
        engage_requested_ = false;
        reanchor_pending_ = false;
        mapper_.disengage();
        spdlog::info("mapper '{}': disengaged", name_);
        break;
      case msg::OPERATOR_RESET: break;
      case msg::OPERATOR_SET_SCALE: {
        mapping::MappingParams params = mapper_.params();
        params.scale_translation = operator_msg_.translation_scale();
        params.scale_rotation = operator_msg_.rotation_scale();
        try {
          mapper_.setParams(params);  // re-anchors, so the slave does not jump
          spdlog::info("mapper '{}': scale set to {} / {}", name_, params.scale_translation, params.scale_rotation);
        } catch (const std::invalid_argument& e) {
          spdlog::warn("mapper '{}': set_scale refused: {}", name_, e.what());
        }
        break;
      }
    }
  }
}

void MapperNode::handleSlaveJointState(std::int64_t now_ns) {
  while (slave_sub_.take(slave_msg_)) {
    const bool valid = station::jointsFromMessage(slave_msg_, slave_robot_.model.jointCount(), q_slave_);
    // Slave samples carry the source time of the command they follow (0 before any): judge
    // their age by publish time.
    if (!station::isAccepted(slave_guard_.check(slave_msg_.sequence_number(), slave_msg_.publish_time_ns(),
                                                slave_msg_.publish_time_ns(), now_ns, valid))) {
      continue;
    }
    kin::forwardKinematics(slave_robot_.model, q_slave_, slave_data_);
    have_slave_ = true;
  }
}

void MapperNode::handleSlaveStatus() {
  while (status_sub_.take(slave_status_msg_)) {
    // A slave that holds is engaged by the operator and waits for commands that start at its EE
    // (after an engage, a stream timeout, or a restart of this mapper, which lost the operator's
    // ENGAGE): engage and re-anchor there. An idle or e-stopped slave is left alone.
    if (slave_status_msg_.state() == msg::STATION_HOLDING &&
        slave_status_msg_.station_name().to_string() == config_.slave_name) {
      engage_requested_ = true;
      reanchor_pending_ = true;
      anchor_source_ = SlaveAnchor::kSlavePose;
    }
  }
}

void MapperNode::handleMasterJointState(std::int64_t now_ns) {
  if (!master_sub_.take(master_msg_)) {
    if (have_master_ && !master_timed_out_ &&
        now_ns - master_guard_.lastAcceptedNs() > static_cast<std::int64_t>(config_.master_timeout_s * 1e9)) {
      master_timed_out_ = true;  // stop commanding: the slave times out and holds
      ++master_timeouts_;
      spdlog::warn("mapper '{}': no master sample for {} s, commands stopped", name_, config_.master_timeout_s);
    }
    return;
  }
  const bool valid = station::jointsFromMessage(master_msg_, master_robot_.model.jointCount(), q_master_);
  const station::SampleVerdict verdict = master_guard_.check(
      master_msg_.sequence_number(), master_msg_.source_time_ns(), master_msg_.publish_time_ns(), now_ns, valid);
  if (!station::isAccepted(verdict)) return;
  if (master_timed_out_ || verdict == station::SampleVerdict::kRestarted) {
    master_timed_out_ = false;
    // The master may have moved meanwhile: re-anchor it, and continue from the last target (if
    // the slave timed out too, its holding status re-anchors at its pose instead).
    if (engage_requested_ && !reanchor_pending_) {
      reanchor_pending_ = true;
      anchor_source_ = SlaveAnchor::kLastTarget;
    }
  }
  kin::forwardKinematics(master_robot_.model, q_master_, master_data_);  // eq 4.1: master FK
  have_master_ = true;
  const double time = static_cast<double>(master_msg_.source_time_ns() - time_origin_ns_) * 1e-9;
  mapping::MappingOutput output;
  if (engage_requested_ && reanchor_pending_) {
    tryEngage(time);
    output.slave_base_T_target = mapper_.lastTarget();
    output.status = mapper_.engaged() ? mapping::MappingStatus::kEngaged : mapping::MappingStatus::kDisengaged;
  } else {
    mapper_.update(master_data_.base_T_ee(), time, output);  // eqs 4.2-4.3
  }
  if (output.status == mapping::MappingStatus::kEngaged || output.status == mapping::MappingStatus::kDisengaged) {
    publishCommand(output, master_msg_.source_time_ns(), now_ns);
  }
}

void MapperNode::publishCommand(const mapping::MappingOutput& output, std::int64_t source_time_ns, std::int64_t now_ns) {
  command_msg_.sequence_number(++command_sequence_);
  command_msg_.source_time_ns(source_time_ns);
  command_msg_.publish_time_ns(now_ns);
  station::toMessage(output.slave_base_T_target, command_msg_.base_T_target());
  for (int i = 0; i < 6; ++i) command_msg_.twist()[static_cast<size_t>(i)] = output.twist_slave_base[i];
  command_msg_.engaged(output.movesSlave());
  if (!command_pub_.write(command_msg_)) ++write_failures_;
}

void MapperNode::publishStatus(std::int64_t now_ns, bool force) {
  msg::StationStatus& status = status_pub_.status();
  status.state(mapper_.engaged() ? msg::STATION_ENGAGED : msg::STATION_IDLE);
  status_pub_.setStream(master_guard_);
  if (status_pub_.publishIfDue(now_ns, force)) master_guard_.resetMaxima();
}

int MapperNode::run() {
  publishStatus(transport::wallClockNs(), true);
  bool was_engaged = false;
  while (!station::ShutdownSignal::requested()) {
    master_sub_.waitUntil(std::chrono::steady_clock::now() + kIdleWake);
    const std::int64_t now_ns = transport::wallClockNs();
    handleOperatorCommands();
    handleSlaveJointState(now_ns);
    handleSlaveStatus();
    handleMasterJointState(now_ns);
    const bool changed = mapper_.engaged() != was_engaged;
    was_engaged = mapper_.engaged();
    publishStatus(now_ns, changed);
  }
  const station::StreamCounters& counters = master_guard_.counters();
  spdlog::info("mapper '{}': stopped; master samples received {}, accepted {}, rejected {}, stale {}, restarts {}; "
               "commands published {}, write failures {}, anchors {}, master timeouts {}",
               name_, counters.received, counters.accepted, counters.rejected, counters.stale, counters.restarts,
               command_sequence_, write_failures_, reanchors_, master_timeouts_);
  return 0;
}

}  // namespace teleop::mapper
