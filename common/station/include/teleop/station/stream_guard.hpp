#pragma once
#include <cstdint>

namespace teleop::station {

/// What a station does with one streamed sample.
enum class SampleVerdict {
  kAccepted,
  kRestarted,   ///< sequence went back but the sample is newer: the writer restarted; accepted
  kInvalid,     ///< payload failed validation (NaN, Inf, wrong joint count, bad pose)
  kOutOfOrder,  ///< sequence and publish time not newer than the last accepted sample
  kStale,       ///< source sample older than the allowed age
};

inline bool isAccepted(SampleVerdict verdict) {
  return verdict == SampleVerdict::kAccepted || verdict == SampleVerdict::kRestarted;
}

/// Counts of a stream since start-up (reported in StationStatus).
struct StreamCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;  ///< invalid or out of order
  std::uint64_t stale = 0;
  std::uint64_t restarts = 0;
};

/// Gatekeeper of one input stream: orders samples by sequence number, drops stale ones, counts
/// everything, and keeps the latencies of the last accepted sample. Real-time safe.
class StreamGuard {
 public:
  /// @param max_age_ns a sample whose source time is older than this at arrival is stale.
  explicit StreamGuard(std::int64_t max_age_ns) : max_age_ns_(max_age_ns) {}

  /// Judges a sample that arrived at now_ns; `payload_valid` is the caller's content check.
  SampleVerdict check(std::uint64_t sequence, std::int64_t source_time_ns, std::int64_t publish_time_ns,
                      std::int64_t now_ns, bool payload_valid);

  const StreamCounters& counters() const { return counters_; }
  bool hasSample() const { return has_sample_; }
  /// Arrival time of the last accepted sample [ns].
  std::int64_t lastAcceptedNs() const { return last_arrival_ns_; }
  std::int64_t lastSourceTimeNs() const { return last_source_ns_; }
  /// publish -> arrival of the last accepted sample [ns] (one hop).
  std::int64_t lastHopLatencyNs() const { return last_hop_ns_; }
  /// master source time -> arrival of the last accepted sample [ns].
  std::int64_t lastSourceLatencyNs() const { return last_source_latency_ns_; }
  /// Largest latencies since the last resetMaxima() [ns].
  std::int64_t maxHopLatencyNs() const { return max_hop_ns_; }
  std::int64_t maxSourceLatencyNs() const { return max_source_latency_ns_; }
  void resetMaxima() { max_hop_ns_ = max_source_latency_ns_ = 0; }

 private:
  std::int64_t max_age_ns_;
  StreamCounters counters_;
  bool has_sample_ = false;
  std::uint64_t last_sequence_ = 0;
  std::int64_t last_publish_ns_ = 0;
  std::int64_t last_source_ns_ = 0;
  std::int64_t last_arrival_ns_ = 0;
  std::int64_t last_hop_ns_ = 0;
  std::int64_t last_source_latency_ns_ = 0;
  std::int64_t max_hop_ns_ = 0;
  std::int64_t max_source_latency_ns_ = 0;
};

}  // namespace teleop::station
