#pragma once
#include <array>
#include <chrono>
#include <cstdint>

#include "teleop/slave/controller_params.hpp"

namespace teleop::slave {

/// The times of the latest refused-unsafe commands (too fast, outside the workspace, tracking
/// error), to tell an honest glitch (one breach, the slave holds and the mapper re-anchors) from a
/// sender that keeps breaching: `count` breaches within `window` latch a fault. Real-time safe.
class BreachHistory {
 public:
  /// count in [1, kMaxBreachFaultCount] (the declared range of breach_fault_count).
  BreachHistory(int count, std::chrono::nanoseconds window);

  /// Notes a breach at now_mono_ns; true when it is the count-th within the window.
  bool noteBreach(std::int64_t now_mono_ns);
  void clear() { size_ = 0; }

 private:
  std::array<std::int64_t, kMaxBreachFaultCount> times_{};
  int count_;
  std::int64_t window_ns_;
  int next_ = 0;  ///< where the next breach goes (a ring of the last count_ breaches)
  int size_ = 0;
};

}  // namespace teleop::slave
