#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"

namespace teleop::console {

/// One operator command on its way to the stations, and which of them have confirmed it: a
/// station confirms when its Status acknowledges one of this command's writes (sequence number
/// and publish time, echoed from the sample it took) with APPLIED or NO_EFFECT; for an ESTOP its
/// state must also be ESTOPPED. REFUSED is final for that station. Pure bookkeeping: the console
/// (OperatorConsole::service) feeds it the Status samples.
class CommandTracker {
 public:
  using Clock = std::chrono::steady_clock;

  enum class StationState { kWaiting, kConfirmed, kRefused };
  struct Station {
    std::string name;
    StationState state = StationState::kWaiting;
    std::string note;           ///< the station's reason, when refused
    Clock::duration elapsed{};  ///< from started() to the confirmation (or refusal)
  };

  /// `stations`: who must confirm; `started`: when the command was issued (elapsed times count
  /// from it). Throws std::invalid_argument when `stations` is empty.
  CommandTracker(msg::OperatorCommandKind kind, const std::vector<std::string>& stations,
                 Clock::time_point started = Clock::now());

  /// A write of this command (the first, or a resend).
  void addWrite(std::uint64_t sequence, std::int64_t publish_time_ns, Clock::time_point at);
  /// A Status sample as received.
  void onStatus(const msg::StationStatus& status, Clock::time_point now);

  /// The same command issued through another console (another participant): a station still
  /// waiting here takes the other's confirmation or refusal, its elapsed time counted from this
  /// tracker's start. Throws std::invalid_argument for another kind of command.
  void merge(const CommandTracker& other);

  msg::OperatorCommandKind kind() const { return kind_; }
  /// Every station has confirmed or refused.
  bool done() const;
  bool allConfirmed() const;
  const std::vector<Station>& stations() const { return stations_; }
  Clock::time_point started() const { return started_; }
  Clock::time_point lastWrite() const { return last_write_; }
  std::size_t writes() const { return writes_.size(); }
  /// E.g. "estop confirmed by master (4.1 ms), mapper (3.0 ms); NOT confirmed by slave after
  /// 5000.0 ms".
  std::string summary(Clock::time_point now) const;

 private:
  struct Write {
    std::uint64_t sequence;
    std::int64_t publish_time_ns;
  };
  bool isOurs(const msg::StationStatus& status) const;

  msg::OperatorCommandKind kind_;
  std::vector<Station> stations_;
  std::vector<Write> writes_;  ///< the last kMaxWrites writes
  Clock::time_point started_;
  Clock::time_point last_write_{};
  static constexpr std::size_t kMaxWrites = 256;
};

/// "engage", "estop", ... as teleopctl spells the commands.
const char* commandName(msg::OperatorCommandKind kind);

}  // namespace teleop::console
