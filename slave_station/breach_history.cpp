#include "breach_history.hpp"

#include <algorithm>

namespace teleop::slave {

BreachHistory::BreachHistory(int count, std::chrono::nanoseconds window)
    : count_(std::clamp(count, 1, kMaxBreachFaultCount)), window_ns_(window.count()) {}

bool BreachHistory::noteBreach(std::int64_t now_mono_ns) {
  times_[static_cast<std::size_t>(next_)] = now_mono_ns;
  next_ = (next_ + 1) % count_;
  size_ = std::min(size_ + 1, count_);
  if (size_ < count_) return false;
  // The ring is full: next_ is now the oldest of the last count_ breaches.
  return now_mono_ns - times_[static_cast<std::size_t>(next_)] <= window_ns_;
}

}  // namespace teleop::slave
