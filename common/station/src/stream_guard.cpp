#include "teleop/station/stream_guard.hpp"

#include <algorithm>

namespace teleop::station {

SampleVerdict StreamGuard::check(std::uint64_t sequence, std::int64_t source_time_ns, std::int64_t publish_time_ns,
                                 std::int64_t now_ns, bool payload_valid) {
  ++counters_.received;
  if (!payload_valid) {
    ++counters_.rejected;
    return SampleVerdict::kInvalid;
  }
  // Written so that a garbage time (e.g. near INT64_MIN) cannot overflow the subtraction.
  if (source_time_ns < now_ns - max_age_ns_) {
    ++counters_.stale;
    return SampleVerdict::kStale;
  }
  SampleVerdict verdict = SampleVerdict::kAccepted;
  if (has_sample_ && sequence <= last_sequence_) {
    // A restarted writer counts from 0 again; its samples are newer in time. Anything else that
    // goes back is a duplicate or a reordered datagram.
    if (publish_time_ns <= last_publish_ns_) {
      ++counters_.rejected;
      return SampleVerdict::kOutOfOrder;
    }
    ++counters_.restarts;
    verdict = SampleVerdict::kRestarted;
  }
  has_sample_ = true;
  last_sequence_ = sequence;
  last_publish_ns_ = publish_time_ns;
  last_source_ns_ = source_time_ns;
  last_arrival_ns_ = now_ns;
  last_hop_ns_ = now_ns - publish_time_ns;
  last_source_latency_ns_ = now_ns - source_time_ns;
  max_hop_ns_ = std::max(max_hop_ns_, last_hop_ns_);
  max_source_latency_ns_ = std::max(max_source_latency_ns_, last_source_latency_ns_);
  ++counters_.accepted;
  return verdict;
}

}  // namespace teleop::station
