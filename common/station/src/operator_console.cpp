#include "teleop/station/operator_console.hpp"

#include <thread>

#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::station {

OperatorConsole::OperatorConsole(transport::Participant& participant)
    : command_pub_(participant, transport::topics::kOperatorCommand),
      status_sub_(participant, [] {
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
    case msg::STATION_STARTING: return "starting";
    case msg::STATION_IDLE: return "idle";
    case msg::STATION_ENGAGED: return "engaged";
    case msg::STATION_HOLDING: return "holding";
    case msg::STATION_ESTOPPED: return "estopped";
    case msg::STATION_FAULT: return "fault";
  }
  return "unknown";
}

const char* toString(msg::SolverStatus status) {
  switch (status) {
    case msg::SOLVER_NONE: return "none";
    case msg::SOLVER_CONVERGED: return "converged";
    case msg::SOLVER_DEGRADED: return "degraded";
    case msg::SOLVER_NOT_CONVERGED: return "not_converged";
    case msg::SOLVER_AT_JOINT_LIMIT: return "at_joint_limit";
  }
  return "unknown";
}

}  // namespace teleop::station
