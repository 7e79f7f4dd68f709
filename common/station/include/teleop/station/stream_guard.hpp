#pragma once
#include <array>
#include <cstdint>

#include "teleop/transport/sample_origin.hpp"

namespace teleop::station {

/// What a station does with one streamed sample.
enum class SampleVerdict {
  kAccepted,
  kNewWriter,     ///< first sample of a writer that took over a silent one (a restarted sender); accepted,
                  ///< and the station treats it as a re-anchor, never as a continuation
  kInvalid,       ///< payload failed validation (NaN, Inf, wrong joint count, bad pose), or its source
                  ///< time is later than its publish time
  kOutOfOrder,    ///< sequence not newer than the writer's last accepted sample
  kStale,         ///< source sample older than the allowed age
  kFuture,        ///< publish or source time later than now plus the clock-skew tolerance
  kSecondWriter,  ///< another writer while the stream's writer is alive: single-writer streams only
};

inline bool isAccepted(SampleVerdict verdict) {
  return verdict == SampleVerdict::kAccepted || verdict == SampleVerdict::kNewWriter;
}

const char* toString(SampleVerdict verdict);

/// The stamps every streamed sample carries (wall clock, ns since the epoch).
struct SampleStamp {
  std::uint64_t sequence = 0;
  std::int64_t source_time_ns = 0;
  std::int64_t publish_time_ns = 0;
};

/// Limits of one input stream, no defaults of their own: each station fills them from its
/// deployment section's declared keys (max_sample_age_s, max_clock_skew_s, ...). Left at 0, every
/// sample is stale (fail closed).
struct StreamGuardParams {
  std::int64_t max_age_ns = 0;         ///< source older than this at arrival: stale
  std::int64_t max_future_ns = 0;      ///< stamps later than now + this: future-dated (clock skew)
  std::int64_t writer_silence_ns = 0;  ///< pinned writer silent this long: another may take over
};

/// Counts of a stream since start-up (reported in StationStatus).
struct StreamCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;        ///< invalid or out of order
  std::uint64_t stale = 0;
  std::uint64_t future = 0;          ///< future-dated
  std::uint64_t second_writer = 0;   ///< from a writer other than the stream's while it is alive
  std::uint64_t writer_changes = 0;  ///< a new writer took over a silent one
};

/// Gatekeeper of one single-writer input stream. It pins the stream to the DDS writer (GUID) of
/// its first valid sample; another writer is refused while that one is alive, and may take over
/// only after the pinned writer has been silent for writer_silence_ns of monotonic time. Within a
/// writer, samples must be newer by sequence number. Wall-clock stamps must be consistent
/// (source <= publish <= now + skew) and fresh (source >= now - max age). Counts everything and
/// keeps the latencies of the last accepted sample. Real-time safe.
class StreamGuard {
 public:
  explicit StreamGuard(const StreamGuardParams& params) : params_(params) {}

  /// Judges a sample that arrived at now_wall_ns (wall clock, for age and skew) with the origin
  /// the subscriber gave it (writer GUID, monotonic arrival); `payload_valid` is the caller's
  /// content check.
  SampleVerdict check(const SampleStamp& stamp, const transport::SampleOrigin& origin, std::int64_t now_wall_ns,
                      bool payload_valid);

  const StreamCounters& counters() const { return counters_; }
  bool hasSample() const { return has_sample_; }
  /// Monotonic arrival time of the last accepted sample [ns].
  std::int64_t lastAcceptedMonoNs() const { return last_arrival_mono_ns_; }
  std::int64_t lastSourceTimeNs() const { return last_source_ns_; }
  /// The writer the stream is pinned to (zeros before the first sample).
  const std::array<std::uint8_t, 16>& writer() const { return writer_; }
  /// publish -> arrival of the last accepted sample [ns] (one hop, wall clocks of two hosts).
  std::int64_t lastHopLatencyNs() const { return last_hop_ns_; }
  /// master source time -> arrival of the last accepted sample [ns].
  std::int64_t lastSourceLatencyNs() const { return last_source_latency_ns_; }
  /// Largest latencies since the last resetMaxima() [ns].
  std::int64_t maxHopLatencyNs() const { return max_hop_ns_; }
  std::int64_t maxSourceLatencyNs() const { return max_source_latency_ns_; }
  void resetMaxima() { max_hop_ns_ = max_source_latency_ns_ = 0; }

 private:
  StreamGuardParams params_;
  StreamCounters counters_;
  bool has_sample_ = false;
  std::array<std::uint8_t, 16> writer_{};
  std::uint64_t last_sequence_ = 0;
  std::int64_t last_source_ns_ = 0;
  std::int64_t last_arrival_mono_ns_ = 0;
  std::int64_t last_hop_ns_ = 0;
  std::int64_t last_source_latency_ns_ = 0;
  std::int64_t max_hop_ns_ = 0;
  std::int64_t max_source_latency_ns_ = 0;
};

}  // namespace teleop::station
