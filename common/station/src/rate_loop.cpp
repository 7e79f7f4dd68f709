#include "teleop/station/rate_loop.hpp"

#include <algorithm>
#include <thread>

#include "teleop/process/shutdown_signal.hpp"

namespace teleop::station {

RateLoop::RateLoop(double rate_hz, const StopRequest* stop)
    : stop_(stop),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / rate_hz))),
      next_(std::chrono::steady_clock::now()) {}

bool RateLoop::waitNext() {
  next_ += period_;
  const auto now = std::chrono::steady_clock::now();
  if (next_ < now) {
    ++overruns_;
    next_ = now;
  }
  constexpr auto kPoll = std::chrono::milliseconds(50);
  while (!stopRequested()) {
    const auto remaining = next_ - std::chrono::steady_clock::now();
    if (remaining <= std::chrono::steady_clock::duration::zero()) break;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(remaining, kPoll));
  }
  ++cycles_;
  return !stopRequested();
}

bool RateLoop::stopRequested() const {
  return stop_ != nullptr ? stop_->requested() : process::ShutdownSignal::requested();
}

}  // namespace teleop::station
