#pragma once
#include <atomic>
#include <cstdint>
#include <string>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/transport/sample_origin.hpp"

namespace teleop::station {

/// A station's emergency stop, latched the moment an ESTOP arrives and kept on disk so that it
/// survives a restart of the station (a crash, kill -9, systemd restarting it). Only RESET
/// clears it. The latch is set on the DDS reception thread (onOperatorCommandArrival), so an
/// e-stop never waits behind other operator traffic in a queue and cannot be dropped by one.
///
/// Any ESTOP latches, whatever station it names and however old it is (a late joiner's replay of
/// the console's history): a safety stop is never filtered out.
class EstopLatch {
 public:
  /// Reads the state file (`state_dir`/`station_name`.estop): an existing file means an e-stop
  /// not yet reset. Creates `state_dir` if needed. Throws std::runtime_error naming the path when
  /// the directory cannot be created or written (set-up only).
  EstopLatch(const std::string& state_dir, const std::string& station_name);

  /// Subscriber arrival hook (reception thread): counts an ESTOP. Real-time safe.
  static void onOperatorCommandArrival(void* latch, const msg::OperatorCommand& command,
                                       const transport::SampleOrigin& origin);

  /// Loop: true when an ESTOP arrived since the last call, or the file said so at start-up.
  bool takeTrip();
  /// Loop, on ESTOP: writes the state file (atomically: temporary file, fsync, rename) unless it
  /// is already written for this e-stop, so a storm of ESTOPs costs one write. Returns false if
  /// it could not (the station still holds; it reports the failure).
  bool persistEstop();
  /// Loop, on RESET: removes the state file. Returns false if it could not.
  bool persistReset();

  bool latchedAtStart() const { return latched_at_start_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool latched_at_start_ = false;
  bool pending_start_trip_ = false;
  bool persisted_ = false;  ///< the state file holds the current e-stop
  std::atomic<std::uint64_t> arrived_{0};
  std::uint64_t taken_ = 0;
};

/// Where stations keep their state by default: $TELEOP_STATE_DIR, else
/// $XDG_STATE_HOME/teleop, else $HOME/.local/state/teleop.
std::string defaultStateDir();

}  // namespace teleop::station
