#include "teleop/console/operator_console.hpp"

#include <thread>

#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::console {

OperatorConsole::OperatorConsole(transport::Participant& participant)
    : command_pub_(participant, transport::topics::kOperatorCommand), status_sub_(participant, [] {
        // The console keeps every station's report, so give its mailbox room for bursts.
        transport::TopicSpec<msg::StationStatus> spec = transport::topics::kStatus;
        spec.mailbox_depth = 256;
        return spec;
      }()) {}

bool OperatorConsole::send(msg::OperatorCommandKind kind, const std::string& target, double translation_scale,
                           double rotation_scale) {
  msg::OperatorCommand command;
  command.sequence_number(++sequence_);
  command.publish_time_ns(transport::wallClockNs());
  command.kind(kind);
  command.translation_scale(translation_scale);
  command.rotation_scale(rotation_scale);
  command.target_station(target.substr(0, 32));
  return command_pub_.write(command);
}

std::size_t OperatorConsole::issue(msg::OperatorCommandKind kind, const std::vector<std::string>& stations,
                                   const std::string& target, double translation_scale,
                                   double rotation_scale) {
  msg::OperatorCommand command;
  command.kind(kind);
  command.translation_scale(translation_scale);
  command.rotation_scale(rotation_scale);
  // A safety stop is not addressable: every station stops.
  command.target_station(kind == msg::OPERATOR_ESTOP ? std::string() : target.substr(0, 32));
  for (Issued& earlier : issued_) earlier.superseded = true;
  issued_.push_back({command, CommandTracker(kind, stations)});
  write(issued_.back());
  return issued_.size() - 1;
}

bool OperatorConsole::write(Issued& issued) {
  issued.command.sequence_number(++sequence_);
  issued.command.publish_time_ns(transport::wallClockNs());
  const auto at = Clock::now();
  if (!command_pub_.write(issued.command)) return false;
  issued.tracker.addWrite(issued.command.sequence_number(), issued.command.publish_time_ns(), at);
  return true;
}

void OperatorConsole::rewriteDue() {
  const auto now = Clock::now();
  for (Issued& issued : issued_) {
    const CommandTracker& tracker = issued.tracker;
    if (tracker.done() || issued.superseded) continue;
    const bool estop_due =
        tracker.kind() == msg::OPERATOR_ESTOP && now - tracker.lastWrite() >= kEstopRewritePeriod;
    if (tracker.writes() == 0 || estop_due) write(issued);
  }
}

CommandTracker OperatorConsole::command(msg::OperatorCommandKind kind,
                                        const std::vector<std::string>& stations,
                                        std::chrono::milliseconds timeout, const std::string& target,
                                        double translation_scale, double rotation_scale) {
  const auto deadline = Clock::now() + timeout;
  const std::size_t id = issue(kind, stations, target, translation_scale, rotation_scale);
  while (true) {
    pollStatus();
    if (tracker(id).done() || Clock::now() >= deadline) return tracker(id);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

int OperatorConsole::matchedReaders() const { return command_pub_.matchedReaders(); }

bool OperatorConsole::waitForReaders(int readers, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (command_pub_.matchedReaders() < readers) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

const char* toString(msg::StationState state) {
  switch (state) {
    case msg::STATION_STARTING:
      return "starting";
    case msg::STATION_IDLE:
      return "idle";
    case msg::STATION_ENGAGED:
      return "engaged";
    case msg::STATION_HOLDING:
      return "holding";
    case msg::STATION_ESTOPPED:
      return "estopped";
    case msg::STATION_FAULT:
      return "fault";
  }
  return "unknown";
}

const char* toString(msg::CommandResult result) {
  switch (result) {
    case msg::COMMAND_NONE:
      return "none";
    case msg::COMMAND_APPLIED:
      return "applied";
    case msg::COMMAND_NO_EFFECT:
      return "no_effect";
    case msg::COMMAND_REFUSED:
      return "refused";
  }
  return "unknown";
}

const char* toString(msg::SolverStatus status) {
  switch (status) {
    case msg::SOLVER_NONE:
      return "none";
    case msg::SOLVER_CONVERGED:
      return "converged";
    case msg::SOLVER_DEGRADED:
      return "degraded";
    case msg::SOLVER_NOT_CONVERGED:
      return "not_converged";
    case msg::SOLVER_AT_JOINT_LIMIT:
      return "at_joint_limit";
  }
  return "unknown";
}

}  // namespace teleop::console
