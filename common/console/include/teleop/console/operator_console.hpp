#pragma once
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "teleop/console/command_tracker.hpp"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::console {

/// The operator's side of the system (teleopctl, the launcher): sends OperatorCommands, follows
/// their confirmation by the stations, and keeps the last StationStatus of every station. Not for
/// a control loop.
class OperatorConsole {
 public:
  using Clock = CommandTracker::Clock;
  /// An unconfirmed ESTOP is written again this often (each write a new sample, so a station that
  /// matched late or lost one still gets it), until every station confirmed it or the console
  /// issues another command; other commands are written once (reliable, transient local: a
  /// station that matches later still receives them).
  static constexpr std::chrono::milliseconds kEstopRewritePeriod{100};

  explicit OperatorConsole(transport::Participant& participant);

  /// Publishes one command (reliable, transient local), not followed. `target` empty = all
  /// stations. Returns false if the write failed.
  bool send(msg::OperatorCommandKind kind, const std::string& target = "", double translation_scale = 1.0,
            double rotation_scale = 1.0);

  /// Writes a command that `stations` must confirm (an ESTOP is addressed to all, whatever
  /// `target` says) and returns its id for tracker(). Every pollStatus() follows it: feeds it
  /// the Status samples and rewrites it when due (a failed write too).
  std::size_t issue(msg::OperatorCommandKind kind, const std::vector<std::string>& stations,
                    const std::string& target = "", double translation_scale = 1.0,
                    double rotation_scale = 1.0);
  const CommandTracker& tracker(std::size_t id) const { return issued_.at(id).tracker; }
  /// issue(), then pollStatus() until every station confirmed or refused, or `timeout` passed.
  CommandTracker command(msg::OperatorCommandKind kind, const std::vector<std::string>& stations,
                         std::chrono::milliseconds timeout, const std::string& target = "",
                         double translation_scale = 1.0, double rotation_scale = 1.0);

  /// Waits until at least `readers` stations' command readers are matched, or the timeout.
  bool waitForReaders(int readers, std::chrono::milliseconds timeout);
  /// Stations' command readers matched now.
  int matchedReaders() const;

  /// Takes every status sample that arrived (into lastStatus() and the issued commands'
  /// trackers), then rewrites the issued commands that are due; returns how many samples.
  /// Calls `on_sample` for each.
  template <class Callback>
  int pollStatus(Callback&& on_sample) {
    int count = 0;
    while (status_sub_.take(status_msg_)) {
      last_status_[status_msg_.station_name().to_string()] = status_msg_;
      const auto now = Clock::now();
      for (Issued& issued : issued_) issued.tracker.onStatus(status_msg_, now);
      on_sample(status_msg_);
      ++count;
    }
    rewriteDue();
    return count;
  }
  int pollStatus() {
    return pollStatus([](const msg::StationStatus&) {});
  }

  /// Last status of each station seen so far, by station name.
  const std::map<std::string, msg::StationStatus>& lastStatus() const { return last_status_; }

 private:
  struct Issued {
    msg::OperatorCommand command;
    CommandTracker tracker;
    bool superseded = false;  ///< a later command was issued: never rewritten again
  };
  /// Writes the command with a new sequence number and time; records the write when it succeeded.
  bool write(Issued& issued);
  void rewriteDue();

  transport::Publisher<msg::OperatorCommand> command_pub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  msg::StationStatus status_msg_;
  std::map<std::string, msg::StationStatus> last_status_;
  std::uint64_t sequence_ = 0;
  std::deque<Issued> issued_;  ///< every command issue() wrote, by id
};

/// "idle", "engaged", ... for a station state; "converged", ... for a solver status; "applied",
/// ... for a command result.
const char* toString(msg::StationState state);
const char* toString(msg::SolverStatus status);
const char* toString(msg::CommandResult result);

}  // namespace teleop::console
