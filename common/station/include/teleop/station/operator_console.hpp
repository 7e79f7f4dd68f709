#pragma once
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::station {

/// The operator's side of the system (teleopctl, the launcher): sends OperatorCommands and keeps
/// the last StationStatus of every station. Not for a control loop.
class OperatorConsole {
 public:
  explicit OperatorConsole(transport::Participant& participant);

  /// Publishes one command (reliable, transient local). `target` empty = all stations.
  /// Returns false if the write failed.
  bool send(msg::OperatorCommandKind kind, const std::string& target = "", double translation_scale = 1.0,
            double rotation_scale = 1.0);

  /// Waits until at least `readers` stations' command readers are matched, or the timeout.
  bool waitForReaders(int readers, std::chrono::milliseconds timeout);
  /// Stations' command readers matched now.
  int matchedReaders() const;

  /// Takes every status sample that arrived; returns how many. Calls `on_sample` for each.
  template <class Callback>
  int pollStatus(Callback&& on_sample) {
    int count = 0;
    while (status_sub_.take(status_msg_)) {
      last_status_[status_msg_.station_name().to_string()] = status_msg_;
      on_sample(status_msg_);
      ++count;
    }
    return count;
  }
  int pollStatus() {
    return pollStatus([](const msg::StationStatus&) {});
  }

  /// Last status of each station seen so far, by station name.
  const std::map<std::string, msg::StationStatus>& lastStatus() const { return last_status_; }

 private:
  transport::Publisher<msg::OperatorCommand> command_pub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  msg::StationStatus status_msg_;
  std::map<std::string, msg::StationStatus> last_status_;
  std::uint64_t sequence_ = 0;
};

/// "idle", "engaged", ... for a station state; "converged", ... for a solver status.
const char* toString(msg::StationState state);
const char* toString(msg::SolverStatus status);

}  // namespace teleop::station
