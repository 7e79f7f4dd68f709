#pragma once
#include <chrono>

namespace teleop::station {

/// The slave's rate ceiling (docs/safety.md, promise 6): at most `burst` cycles back to back, and
/// never more than max_rate_hz on average over any span (a generic cell rate algorithm: each
/// cycle pushes a theoretical time `period` ahead; a cycle may run while that time is less than
/// burst - 1 periods ahead of now). Commands that arrive in a bunch (a master's late wake-up, a
/// network hiccup) each get their cycle; a flood gets max_rate_hz cycles a second and no more.
class CycleCeiling {
 public:
  using Clock = std::chrono::steady_clock;

  CycleCeiling(double max_rate_hz, int burst);

  /// Whether a cycle may run at `now`.
  bool allows(Clock::time_point now) const { return now >= earliest(); }
  /// The first time a cycle may run.
  Clock::time_point earliest() const { return theoretical_ - tolerance_; }
  /// A cycle ran at `now` (whether or not allows(now) said so: a watchdog tick runs anyway).
  void consume(Clock::time_point now);

 private:
  Clock::duration period_;     ///< 1 / max_rate_hz
  Clock::duration tolerance_;  ///< (burst - 1) periods
  Clock::time_point theoretical_{};
};

}  // namespace teleop::station
