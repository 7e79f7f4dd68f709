#include "teleop/transport/utc_time_zone.hpp"

#include <cstdlib>
#include <ctime>
#include <mutex>

namespace teleop::transport {

void useUtcTimeZone() {
  static std::once_flag once;
  std::call_once(once, [] {
    ::setenv("TZ", "UTC", 1);
    ::tzset();
  });
}

}  // namespace teleop::transport
