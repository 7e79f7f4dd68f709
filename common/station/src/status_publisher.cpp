#include "teleop/config/duration.hpp"
#include "teleop/station/status_publisher.hpp"

#include "teleop/transport/topics.hpp"

namespace teleop::station {

StatusPublisher::StatusPublisher(transport::Participant& participant, const std::string& station_name, double rate_hz)
    : publisher_(participant, transport::topics::kStatus), period_ns_(config::secondsToDuration(1.0 / rate_hz).count()) {
  status_.station_name(station_name.substr(0, 32));
  status_.state(msg::STATION_STARTING);
  status_.solver_status(msg::SOLVER_NONE);
  status_.secured(participant.secured());
}

void StatusPublisher::setStream(const StreamGuard& guard) {
  const StreamCounters& counters = guard.counters();
  status_.received_count(counters.received);
  status_.rejected_count(counters.rejected);
  status_.stale_count(counters.stale);
  status_.future_count(counters.future);
  status_.foreign_writer_count(counters.second_writer);
  status_.hop_latency_last_ns(guard.lastHopLatencyNs());
  status_.hop_latency_max_ns(guard.maxHopLatencyNs());
  status_.source_latency_last_ns(guard.lastSourceLatencyNs());
  status_.source_latency_max_ns(guard.maxSourceLatencyNs());
}

void StatusPublisher::setMessage(const std::string& text) { status_.message(text.substr(0, 128)); }

bool StatusPublisher::publishIfDue(std::int64_t now_ns, bool force) {
  if (!force && !due(now_ns)) return false;
  last_publish_ns_ = now_ns;
  status_.sequence_number(++sequence_);
  status_.publish_time_ns(now_ns);
  return publisher_.write(status_);
}

}  // namespace teleop::station
