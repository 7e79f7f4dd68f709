#include "master_station.hpp"

#include <spdlog/spdlog.h>

#include "teleop/station/message_conversions.hpp"
#include "teleop/station/rate_loop.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::master {

MasterStation::MasterStation(const config::MasterStationConfig& master_config, const config::RobotConfig& robot,
                             std::unique_ptr<MasterDriver> driver,
                             const transport::TransportConfig& transport_config,
                             const std::string& station_name, const std::string& state_dir, bool exit_at_end)
    : name_(station_name),
      config_(master_config),
      joint_count_(robot.model.jointCount()),
      driver_(std::move(driver)),
      exit_at_end_(exit_at_end),
      participant_(transport_config),
      started_ns_(transport::wallClockNs()),
      operator_(participant_, state_dir, station_name,
                {started_ns_, false, master_config.max_clock_skew.count()}),
      joint_pub_(participant_, transport::topics::kMasterJointState),
      status_pub_(participant_, station_name, master_config.status_rate_hz),
      q_(robot.initial_q),
      qdot_(kin::JointVector::Zero(robot.initial_q.size())) {
  joint_msg_.station_id(name_);
  if (operator_.latchedAtStart()) spdlog::warn("master '{}': {}", name_, operator_.startLatchNote());
  spdlog::info("master '{}': robot '{}' ({} joints), driver {}, {} Hz, domain {}, prefix '{}'", name_,
               robot.model.name(), joint_count_, config_.driver, config_.rate_hz,
               participant_.config().domain_id, participant_.config().topic_prefix);
}

void MasterStation::onEstop() {
  if (core_.onEstop()) spdlog::warn("master '{}': e-stop latched ({})", name_, operator_.statePath());
}

void MasterStation::onReset() { core_.onReset(); }

station::CommandReply MasterStation::onCommand(const msg::OperatorCommand& command) {
  if (command.kind() != msg::OPERATOR_ENGAGE) return {msg::COMMAND_NO_EFFECT, ""};
  switch (core_.onEngage()) {
    case MasterCore::EngageOutcome::kRefusedEstopped:
      return {msg::COMMAND_REFUSED, "e-stopped: RESET first"};
    case MasterCore::EngageOutcome::kStartDriver:
      driver_->start(transport::wallClockNs());
      spdlog::info("master '{}': engaged, driver started", name_);
      break;
    case MasterCore::EngageOutcome::kAlreadyEngaged:
      break;
  }
  return {};
}

namespace {

msg::StationState toMessage(MasterCore::State state) {
  switch (state) {
    case MasterCore::State::kEstopped: return msg::STATION_ESTOPPED;
    case MasterCore::State::kEngaged: return msg::STATION_ENGAGED;
    case MasterCore::State::kIdle: break;
  }
  return msg::STATION_IDLE;
}

}  // namespace

int MasterStation::run() {
  station::RateLoop loop(config_.rate_hz, &stop_);
  // An e-stop latched before this start is in force before the first report says anything.
  operator_.poll(*this, transport::wallClockNs());
  status_pub_.status().state(toMessage(core_.state()));
  operator_.fillStatus(status_pub_.status());
  status_pub_.publishIfDue(transport::wallClockNs(), true);
  while (loop.waitNext()) {
    const std::int64_t now_ns = transport::wallClockNs();
    operator_.poll(*this, now_ns);
    bool new_fault = false;
    if (driver_->read(now_ns, q_, qdot_)) {
      joint_msg_.sequence_number(++sequence_);
      joint_msg_.source_time_ns(now_ns);  // this sample is the source every later one derives from
      joint_msg_.publish_time_ns(now_ns);
      station::toMessage(q_, &qdot_, joint_msg_);
      if (!joint_pub_.write(joint_msg_)) ++write_failures_;
      driver_->prepareNext();
    } else if (driver_fault_.empty()) {
      // No sample: nothing is published, and the mapper's master timeout holds the slave. Said
      // once (the fault path), and in every Status from now on.
      driver_fault_ = "driver fault: " + driver_->faultText();
      spdlog::error("master '{}': {}: publishing nothing more", name_, driver_fault_);
      new_fault = true;
    }
    const bool done = exit_at_end_ && driver_->finished();
    // An acknowledged operator command (teleopctl waits for it) and a new driver fault are
    // reported at once.
    const bool force = operator_.takeReplied() || done || new_fault;
    if (force || status_pub_.due(now_ns)) {
      status_pub_.status().state(toMessage(core_.state()));
      operator_.fillStatus(status_pub_.status());
      if (done) status_pub_.setMessage("scenario complete");
      if (!driver_fault_.empty()) status_pub_.setMessage(driver_fault_);
      status_pub_.publishIfDue(now_ns, force);
    }
    if (done) {
      spdlog::info("master '{}': driver finished", name_);
      break;
    }
  }
  spdlog::info(
      "master '{}': stopped after {} cycles ({} overruns), {} samples published, {} write failures, "
      "{} e-stop state file failures",
      name_, loop.cycles(), loop.overruns(), sequence_, write_failures_, operator_.persistFailures());
  return 0;
}

}  // namespace teleop::master
