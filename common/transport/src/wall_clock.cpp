#include "teleop/transport/wall_clock.hpp"

#include <chrono>

namespace teleop::transport {

std::int64_t wallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace teleop::transport
