#pragma once
#include <chrono>
#include <cstdint>

#include "teleop/station/stop_request.hpp"

namespace teleop::station {

/// Fixed-rate loop on the steady clock. A cycle that overruns is counted and the schedule
/// restarts from now instead of bursting to catch up.
class RateLoop {
 public:
  /// `stop`: the station's stop request (nullptr: only SIGINT / SIGTERM stop it).
  explicit RateLoop(double rate_hz, const StopRequest* stop = nullptr);

  /// Sleeps until the next tick; false once a stop was requested (checked every 50 ms while
  /// sleeping, so slow rates still stop promptly).
  bool waitNext();

  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t cycles() const { return cycles_; }

 private:
  bool stopRequested() const;

  const StopRequest* stop_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_;
  std::uint64_t overruns_ = 0;
  std::uint64_t cycles_ = 0;
};

}  // namespace teleop::station
