#pragma once
#include <atomic>

#include "teleop/process/shutdown_signal.hpp"

namespace teleop::station {

/// Ends one station's run(): its own stop() (a test or a program that embeds the station) or the
/// process's SIGINT / SIGTERM (process::ShutdownSignal). request() is safe from any thread.
class StopRequest {
 public:
  void request() { stop_.store(true, std::memory_order_relaxed); }
  bool requested() const {
    return stop_.load(std::memory_order_relaxed) || process::ShutdownSignal::requested();
  }

 private:
  std::atomic<bool> stop_{false};
};

}  // namespace teleop::station
