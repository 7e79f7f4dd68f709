#include "teleop/station/stream_guard.hpp"

#include <algorithm>
#include <limits>

namespace teleop::station {
namespace {

// a + b, saturated: stamps come from the network and may be anywhere in the int64 range.
std::int64_t saturatedAdd(std::int64_t a, std::int64_t b) {
  if (b > 0 && a > std::numeric_limits<std::int64_t>::max() - b) return std::numeric_limits<std::int64_t>::max();
  if (b < 0 && a < std::numeric_limits<std::int64_t>::min() - b) return std::numeric_limits<std::int64_t>::min();
  return a + b;
}

}  // namespace

const char* toString(SampleVerdict verdict) {
  switch (verdict) {
    case SampleVerdict::kAccepted: return "accepted";
    case SampleVerdict::kNewWriter: return "new_writer";
    case SampleVerdict::kInvalid: return "invalid";
    case SampleVerdict::kOutOfOrder: return "out_of_order";
    case SampleVerdict::kStale: return "stale";
    case SampleVerdict::kFuture: return "future";
    case SampleVerdict::kSecondWriter: return "second_writer";
  }
  return "unknown";
}

SampleVerdict StreamGuard::check(const SampleStamp& stamp, const transport::SampleOrigin& origin,
                                 std::int64_t now_wall_ns, bool payload_valid) {
  ++counters_.received;
  // A sample cannot be published before the sample it derives from.
  if (!payload_valid || stamp.source_time_ns > stamp.publish_time_ns) {
    ++counters_.rejected;
    return SampleVerdict::kInvalid;
  }
  if (stamp.publish_time_ns > saturatedAdd(now_wall_ns, params_.max_future_ns)) {
    ++counters_.future;
    return SampleVerdict::kFuture;
  }
  if (stamp.source_time_ns < saturatedAdd(now_wall_ns, -params_.max_age_ns)) {
    ++counters_.stale;
    return SampleVerdict::kStale;
  }
  SampleVerdict verdict = SampleVerdict::kAccepted;
  if (has_sample_ && origin.writer_guid != writer_) {
    // Monotonic: a wall-clock step can neither keep a dead writer alive nor end a live one.
    if (origin.arrival_mono_ns - last_arrival_mono_ns_ < params_.writer_silence_ns) {
      ++counters_.second_writer;
      return SampleVerdict::kSecondWriter;
    }
    ++counters_.writer_changes;
    verdict = SampleVerdict::kNewWriter;
  } else if (has_sample_ && stamp.sequence <= last_sequence_) {
    ++counters_.rejected;
    return SampleVerdict::kOutOfOrder;
  }
  has_sample_ = true;
  writer_ = origin.writer_guid;
  last_sequence_ = stamp.sequence;
  last_source_ns_ = stamp.source_time_ns;
  last_arrival_mono_ns_ = origin.arrival_mono_ns;
  last_hop_ns_ = now_wall_ns - stamp.publish_time_ns;
  last_source_latency_ns_ = now_wall_ns - stamp.source_time_ns;
  max_hop_ns_ = std::max(max_hop_ns_, last_hop_ns_);
  max_source_latency_ns_ = std::max(max_source_latency_ns_, last_source_latency_ns_);
  ++counters_.accepted;
  return verdict;
}

}  // namespace teleop::station
