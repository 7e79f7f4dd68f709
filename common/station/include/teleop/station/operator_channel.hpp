#pragma once
#include <cstdint>
#include <string>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/station/estop_latch.hpp"
#include "teleop/station/operator_command_filter.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop::station {

/// The operator's commands as every station receives them, with the rules all stations share:
/// - an ESTOP latches on the reception thread (EstopLatch) and is kept on disk;
/// - any ESTOP counts, whichever station it names and however old it is;
/// - the other commands count only when meant for this station now (isForStation);
/// - a RESET meant for this station removes the e-stop state file before the station resets.
/// A station gives its own reactions as a handler with
///   void onEstop();  bool estopped() const;  void onReset();
///   void onCommand(const msg::OperatorCommand&);  // ENGAGE, DISENGAGE, SET_SCALE
class OperatorChannel {
 public:
  struct Options {
    /// Commands published before this time are old history (transient local) and are ignored
    /// (except ESTOP). The mapper keeps the console's standing ENGAGE and scale: it passes the
    /// lowest time.
    std::int64_t accept_since_ns;
    /// DISENGAGE ends the engage whichever station it names (the mapper: it commands the slave
    /// only while the operator wants it to).
    bool disengage_from_any_station = false;
  };

  /// Set-up: reads the e-stop state file and subscribes. Throws (state dir, DDS) with context.
  OperatorChannel(transport::Participant& participant, const std::string& state_dir, const std::string& station_name,
                  Options options)
      : name_(station_name),
        options_(options),
        latch_(state_dir, station_name),
        sub_(participant, transport::topics::kOperatorCommand, &EstopLatch::onOperatorCommandArrival, &latch_) {}

  /// Loop: applies every command that arrived since the last call, in order. No allocation.
  template <class Handler>
  void poll(Handler& station) {
    // The latch was set on the reception thread: no queue can hold an e-stop back or drop it.
    if (latch_.takeTrip()) estop(station);
    while (sub_.take(command_)) {
      const msg::OperatorCommandKind kind = command_.kind();
      if (kind == msg::OPERATOR_ESTOP) {
        estop(station);
        continue;
      }
      if (kind == msg::OPERATOR_DISENGAGE && options_.disengage_from_any_station) {
        station.onCommand(command_);
        continue;
      }
      if (!isForStation(command_, name_, options_.accept_since_ns)) continue;
      if (kind == msg::OPERATOR_RESET) {
        if (station.estopped() && !latch_.persistReset()) ++persist_failures_;
        station.onReset();
        continue;
      }
      station.onCommand(command_);
    }
  }

  bool latchedAtStart() const { return latch_.latchedAtStart(); }
  const std::string& statePath() const { return latch_.path(); }
  /// Commands the mailbox overwrote before the loop took them (an ESTOP is latched before that).
  std::uint64_t overwrittenCount() const { return sub_.overwrittenCount(); }
  /// E-stop state file writes or removals that failed (the station still holds; it reports them).
  std::uint64_t persistFailures() const { return persist_failures_; }

 private:
  template <class Handler>
  void estop(Handler& station) {
    station.onEstop();
    if (!latch_.persistEstop()) ++persist_failures_;
  }

  std::string name_;
  Options options_;
  EstopLatch latch_;
  transport::Subscriber<msg::OperatorCommand> sub_;
  msg::OperatorCommand command_;
  std::uint64_t persist_failures_ = 0;
};

}  // namespace teleop::station
