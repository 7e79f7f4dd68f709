#pragma once
#include <cstdint>

namespace teleop::transport {

/// Wall-clock time [ns since the Unix epoch] (CLOCK_REALTIME), the time base of every
/// source_time_ns and publish_time_ns field. Latencies across hosts are only as good as the
/// hosts' clock synchronisation (PTP or NTP). Real-time safe.
std::int64_t wallClockNs();

}  // namespace teleop::transport
