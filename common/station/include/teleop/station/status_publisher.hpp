#pragma once
#include <cstdint>
#include <string>

#include "teleop/msg/StationStatus.h"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"

namespace teleop::station {

/// Publishes a station's StationStatus (reliable, transient local, keyed by station name) at a
/// fixed rate. The station fills the fields it owns in `status()`; publishIfDue() stamps name,
/// sequence and time and writes when the period has passed.
class StatusPublisher {
 public:
  StatusPublisher(transport::Participant& participant, const std::string& station_name, double rate_hz);

  msg::StationStatus& status() { return status_; }
  /// Copies a stream guard's counters and latencies into the status.
  void setStream(const StreamGuard& guard);
  /// Sets the message text (truncated to the IDL bound).
  void setMessage(const std::string& text);
  /// True when at least one period passed since the last write: a station fills the status only
  /// then (or when it forces a write), not every cycle.
  bool due(std::int64_t now_ns) const { return now_ns - last_publish_ns_ >= period_ns_; }
  /// Writes if at least one period passed since the last write (or `force`). True if written.
  bool publishIfDue(std::int64_t now_ns, bool force = false);

 private:
  transport::Publisher<msg::StationStatus> publisher_;
  msg::StationStatus status_;
  std::int64_t period_ns_;
  std::int64_t last_publish_ns_ = 0;
  std::uint64_t sequence_ = 0;
};

}  // namespace teleop::station
