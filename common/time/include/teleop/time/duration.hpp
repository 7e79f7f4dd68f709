#pragma once
#include <chrono>
#include <cmath>
#include <cstdint>

namespace teleop::time {

// The time vocabulary below every other layer: config files give durations in seconds (keys
// ending in _s), params structs and cores hold std::chrono::nanoseconds, time stamps are int64
// nanoseconds (CLOCK_MONOTONIC or wall clock, said by the name: *_mono_ns, *_ns). These are the
// one conversion between seconds and durations.

/// Seconds as a duration, rounded to the nanosecond. Real-time safe.
inline std::chrono::nanoseconds secondsToDuration(double seconds) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

/// A duration in seconds (for logs and arithmetic in seconds). Real-time safe.
inline double toSeconds(std::chrono::nanoseconds d) { return std::chrono::duration<double>(d).count(); }

/// The time from one nanosecond time stamp to another, in seconds. Real-time safe.
inline double secondsBetween(std::int64_t from_ns, std::int64_t to_ns) {
  return toSeconds(std::chrono::nanoseconds(to_ns - from_ns));
}

}  // namespace teleop::time
