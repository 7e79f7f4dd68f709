#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/station/estop_latch.hpp"
#include "teleop/station/operator_command_filter.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::station {

/// What a station did with an operator command (its acknowledgement in Status). `note` is a
/// string literal: why a command was refused.
struct CommandReply {
  msg::CommandResult result = msg::COMMAND_APPLIED;
  const char* note = "";
};

/// Which command a reply is for, as Status reports it (the console matches it to its writes).
struct CommandStamp {
  std::array<std::uint8_t, 16> writer{};
  std::uint64_t sequence = 0;
  std::int64_t publish_time_ns = 0;
};

/// The operator's commands as every station receives them, with the rules all stations share:
/// - an ESTOP latches on the reception thread (EstopLatch), is kept on disk, and counts whichever
///   station it names and however old it is; it is never refused; it is acknowledged once the
///   state file has it (or its write failed, which persistFailures() counts), so a console's
///   confirmed e-stop survives the station's restart; the file is written off the loop thread;
/// - a RESET clears the e-stop only when written after it (EstopLatch::resetClears), whatever the
///   console's history replays; one older than this start clears nothing else;
/// - the other commands count only when addressed to this station and published since it started
///   (Options::accept_since_ns);
/// - every command but ESTOP and DISENGAGE stamped beyond now + max_clock_skew is refused;
/// - each command meant for this station is acknowledged in its Status (fillStatus): writer,
///   sequence, result, so the console knows it arrived (teleopctl waits for it).
/// A station gives its own reactions as a handler with
///   void onEstop();  void onReset();
///   CommandReply onCommand(const msg::OperatorCommand&);  // ENGAGE, DISENGAGE, SET_SCALE (or void: applied)
class OperatorChannel {
 public:
  struct Options {
    /// Commands published before this time are old history (transient local) and are ignored
    /// (except ESTOP, and a RESET that clears an e-stop). The mapper keeps the console's
    /// standing ENGAGE and scale: it passes the lowest time.
    std::int64_t accept_since_ns;
    /// DISENGAGE ends the engage whichever station it names (the mapper: it commands the slave
    /// only while the operator wants it to).
    bool disengage_from_any_station = false;
    /// Commands stamped later than now + this are refused; an ESTOP's latch time is its stamp
    /// moved into [arrival - this, arrival + this] (EstopLatch). No default of its own: the
    /// station's max_clock_skew_s.
    std::int64_t max_clock_skew_ns = 0;
  };

  /// Set-up: reads the e-stop state file and subscribes. Throws (state dir, DDS) with context.
  OperatorChannel(transport::Participant& participant, const std::string& state_dir,
                  const std::string& station_name, Options options)
      : name_(station_name),
        options_(options),
        latch_(state_dir, station_name, options.max_clock_skew_ns, transport::wallClockNs()),
        sub_(participant, transport::topics::kOperatorCommand, &EstopLatch::onOperatorCommandArrival,
             &latch_) {}

  /// Loop: applies every command that arrived since the last call, in order. No allocation.
  template <class Handler>
  void poll(Handler& station, std::int64_t now_wall_ns) {
    // The latch was set on the reception thread: no queue can hold an e-stop back or drop it.
    if (latch_.takeTrip(now_wall_ns)) station.onEstop();
    while (sub_.take(command_, origin_)) handle(station, now_wall_ns);
    latch_.persist(now_wall_ns);
    if (pending_estop_ && latch_.settled()) {
      reply({msg::COMMAND_APPLIED, ""}, *pending_estop_);
      pending_estop_.reset();
    }
  }
  template <class Handler>
  void poll(Handler& station) {
    poll(station, transport::wallClockNs());
  }

  bool estopped() const { return latch_.latched(); }
  bool latchedAtStart() const { return latch_.latchedAtStart(); }
  /// Why the state file found at start counts as an e-stop though it is no valid record.
  const std::string& startProblem() const { return latch_.startProblem(); }
  /// For the station's start-up log, when latchedAtStart(): "e-stop latched before this start
  /// (PATH[, which PROBLEM]): e-stopped until an operator RESET written after it".
  std::string startLatchNote() const {
    return "e-stop latched before this start (" + latch_.path() +
           (latch_.startProblem().empty() ? "" : ", which " + latch_.startProblem()) +
           "): e-stopped until an operator RESET written after it";
  }
  const std::string& statePath() const { return latch_.path(); }
  /// Commands the mailbox overwrote before the loop took them (an ESTOP is latched before that).
  std::uint64_t overwrittenCount() const { return sub_.overwrittenCount(); }
  /// E-stop state file writes or removals that failed (the station still holds; it reports them).
  std::uint64_t persistFailures() const { return latch_.writeFailures(); }
  /// Blocks until the e-stop state file holds the latch's state (tests).
  void flushStateFile() { latch_.flush(); }
  /// Commands refused (future-dated; a RESET written before the e-stop).
  std::uint64_t refusedCount() const { return refused_; }

  /// True once after a command was acknowledged: the station publishes its Status now.
  bool takeReplied() {
    const bool replied = replied_;
    replied_ = false;
    return replied;
  }
  /// Writes the acknowledgement and the e-stop's time into a Status.
  void fillStatus(msg::StationStatus& status) const {
    status.command_writer(replied_to_.writer);
    status.command_sequence(replied_to_.sequence);
    status.command_publish_time_ns(replied_to_.publish_time_ns);
    status.command_result(reply_.result);
    status.command_note(reply_.note);
    status.estop_latched_ns(latch_.latched() ? latch_.latchedAtNs() : 0);
    status.command_refused_count(refused_);
  }

 private:
  template <class Handler>
  void handle(Handler& station, std::int64_t now_wall_ns) {
    const msg::OperatorCommandKind kind = command_.kind();
    if (kind == msg::OPERATOR_ESTOP) {
      latch_.noteEstop(command_, origin_, now_wall_ns);
      station.onEstop();
      // Acknowledged once the state file has the latch (poll): the newest ESTOP's stamp.
      pending_estop_ = stampOfCommand();
      return;
    }
    const bool addressed = isAddressedTo(command_, name_);
    if (kind == msg::OPERATOR_DISENGAGE && options_.disengage_from_any_station) {
      const CommandReply result = apply(station);  // the safe direction: never refused
      if (addressed) reply(result);
      return;
    }
    if (!addressed) return;
    if (isFutureDated(command_, now_wall_ns, options_.max_clock_skew_ns) && kind != msg::OPERATOR_DISENGAGE) {
      refuse("stamped in the future: check the console's clock");
      return;
    }
    const bool current = command_.publish_time_ns() >= options_.accept_since_ns;
    if (kind == msg::OPERATOR_RESET) {
      reset(station, current);
      return;
    }
    if (current) reply(apply(station));
  }

  template <class Handler>
  void reset(Handler& station, bool current) {
    if (latch_.latched()) {
      if (!latch_.resetClears(command_, origin_)) {
        // Old history is not the operator speaking now: ignored, not refused.
        if (current) refuse("written before the e-stop");
        return;
      }
      latch_.clear();
    } else if (!current) {
      return;
    }
    station.onReset();
    reply({msg::COMMAND_APPLIED, ""});
  }

  template <class Handler>
  CommandReply apply(Handler& station) {
    if constexpr (std::is_void_v<decltype(station.onCommand(command_))>) {
      station.onCommand(command_);
      return {};
    } else {
      return station.onCommand(command_);
    }
  }

  void refuse(const char* note) {
    ++refused_;
    reply({msg::COMMAND_REFUSED, note});
  }

  /// Status acknowledges the newest command: an ESTOP still waiting for its state file is
  /// superseded (the console writes an unconfirmed ESTOP again, and the settled latch
  /// acknowledges that at once).
  void reply(const CommandReply& reply) {
    pending_estop_.reset();
    this->reply(reply, stampOfCommand());
  }
  void reply(const CommandReply& reply, const CommandStamp& to) {
    reply_ = reply;
    replied_to_ = to;
    replied_ = true;
  }
  CommandStamp stampOfCommand() const {
    return {origin_.writer_guid, command_.sequence_number(), command_.publish_time_ns()};
  }

  std::string name_;
  Options options_;
  EstopLatch latch_;
  transport::Subscriber<msg::OperatorCommand> sub_;
  msg::OperatorCommand command_;
  transport::SampleOrigin origin_;
  /// An ESTOP taken but not yet acknowledged: the state file does not have its latch yet.
  std::optional<CommandStamp> pending_estop_;
  std::uint64_t refused_ = 0;
  CommandReply reply_{msg::COMMAND_NONE, ""};
  CommandStamp replied_to_;
  bool replied_ = false;
};

}  // namespace teleop::station
