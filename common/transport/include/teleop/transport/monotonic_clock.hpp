#pragma once
#include <chrono>
#include <cstdint>

namespace teleop::transport {

/// Monotonic time [ns] (CLOCK_MONOTONIC, std::chrono::steady_clock): the time base of every
/// timeout, period and age a station measures on itself. Unlike the wall clock it never steps
/// (NTP corrections, an operator setting the date), so a watchdog built on it cannot be fooled.
/// Real-time safe.
inline std::int64_t monotonicNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace teleop::transport
