// StreamGuard: the gatekeeper of every input stream. Verdicts (accepted, new writer, invalid,
// out of order / duplicate, stale, future-dated, second writer), the counters reported in
// Status, and the latencies of the last accepted sample; the attacks of a second writer (seq and
// time lockout, interleaving); plus a property test over a writer whose datagrams the network
// duplicates and reorders.
#include "teleop/station/stream_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <limits>
#include <set>
#include <vector>

namespace teleop::station {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kMaxAge = 250 * kMs;
constexpr std::int64_t kSkew = 50 * kMs;
constexpr std::int64_t kSilence = 250 * kMs;

StreamGuardParams params() { return {kMaxAge, kSkew, kSilence}; }

/// A writer's origin as the subscriber reports it: its GUID, and the arrival on the monotonic
/// clock (here equal to the wall clock unless a test steps one of them).
transport::SampleOrigin origin(std::uint8_t writer, std::int64_t arrival_mono_ns) {
  transport::SampleOrigin o;
  o.writer_guid.fill(writer);
  o.arrival_mono_ns = arrival_mono_ns;
  return o;
}

/// One sample as a writer publishes it: source time, then publish time a little later.
struct Sample {
  std::uint64_t sequence;
  std::int64_t source_ns;
  std::int64_t publish_ns;
};

SampleVerdict check(StreamGuard& guard, const Sample& s, std::int64_t now_ns, bool valid = true,
                    std::uint8_t writer = 1) {
  return guard.check({s.sequence, s.source_ns, s.publish_ns}, origin(writer, now_ns), now_ns, valid);
}

void expectCounters(const StreamGuard& guard, std::uint64_t received, std::uint64_t accepted, std::uint64_t rejected,
                    std::uint64_t stale, std::uint64_t writer_changes) {
  const StreamCounters& c = guard.counters();
  EXPECT_EQ(c.received, received);
  EXPECT_EQ(c.accepted, accepted);
  EXPECT_EQ(c.rejected, rejected);
  EXPECT_EQ(c.stale, stale);
  EXPECT_EQ(c.writer_changes, writer_changes);
}

TEST(StreamGuard, StartsEmpty) {
  const StreamGuard guard(params());
  EXPECT_FALSE(guard.hasSample());
  expectCounters(guard, 0, 0, 0, 0, 0);
  EXPECT_EQ(guard.maxHopLatencyNs(), 0);
  EXPECT_EQ(guard.maxSourceLatencyNs(), 0);
}

TEST(StreamGuard, AcceptsAnIncreasingStreamAndKeepsItsLatencies) {
  StreamGuard guard(params());
  const std::int64_t t0 = 5'000 * kMs;
  for (std::uint64_t k = 1; k <= 10; ++k) {
    const std::int64_t source = t0 + static_cast<std::int64_t>(k) * 10 * kMs;
    const std::int64_t publish = source + 2 * kMs;                              // mapper's processing
    const std::int64_t now = publish + static_cast<std::int64_t>(k) * 100'000;  // hop grows with k
    EXPECT_EQ(guard.check({k, source, publish}, origin(1, now), now, true), SampleVerdict::kAccepted);
    EXPECT_TRUE(guard.hasSample());
    EXPECT_EQ(guard.lastAcceptedMonoNs(), now);
    EXPECT_EQ(guard.lastSourceTimeNs(), source);
    EXPECT_EQ(guard.lastHopLatencyNs(), now - publish);
    EXPECT_EQ(guard.lastSourceLatencyNs(), now - source);
    EXPECT_EQ(guard.maxHopLatencyNs(), now - publish);  // the latest is the largest here
    EXPECT_EQ(guard.maxSourceLatencyNs(), now - source);
  }
  expectCounters(guard, 10, 10, 0, 0, 0);
}

TEST(StreamGuard, GapsInTheSequenceAreNotRejections) {
  // Lost datagrams leave holes; what arrives is still newer.
  StreamGuard guard(params());
  EXPECT_EQ(check(guard, {1, 0, 1}, 2), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {7, 60, 61}, 62), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {1000, 900, 901}, 902), SampleVerdict::kAccepted);
  expectCounters(guard, 3, 3, 0, 0, 0);
}

TEST(StreamGuard, DuplicateIsRejectedAndChangesNothing) {
  StreamGuard guard(params());
  const Sample s{4, 100 * kMs, 101 * kMs};
  ASSERT_EQ(check(guard, s, 103 * kMs), SampleVerdict::kAccepted);
  // The same datagram again, later (the impairment's duplication, or a reliable resend).
  EXPECT_EQ(check(guard, s, 140 * kMs), SampleVerdict::kOutOfOrder);
  EXPECT_FALSE(isAccepted(SampleVerdict::kOutOfOrder));
  expectCounters(guard, 2, 1, 1, 0, 0);
  // The duplicate's (longer) latency is not the last accepted sample's.
  EXPECT_EQ(guard.lastAcceptedMonoNs(), 103 * kMs);
  EXPECT_EQ(guard.lastHopLatencyNs(), 2 * kMs);
  EXPECT_EQ(guard.maxHopLatencyNs(), 2 * kMs);
}

TEST(StreamGuard, OlderSampleArrivingLateIsOutOfOrder) {
  StreamGuard guard(params());
  ASSERT_EQ(check(guard, {5, 50 * kMs, 51 * kMs}, 52 * kMs), SampleVerdict::kAccepted);
  // Sample 3 was overtaken by sample 5: lower sequence and older publish time.
  EXPECT_EQ(check(guard, {3, 30 * kMs, 31 * kMs}, 53 * kMs), SampleVerdict::kOutOfOrder);
  EXPECT_EQ(guard.lastSourceTimeNs(), 50 * kMs);
  // The stream goes on from where it was.
  EXPECT_EQ(check(guard, {6, 60 * kMs, 61 * kMs}, 62 * kMs), SampleVerdict::kAccepted);
  expectCounters(guard, 3, 2, 1, 0, 0);
}

TEST(StreamGuard, InvalidPayloadIsRejectedBeforeAnythingElse) {
  StreamGuard guard(params());
  // An invalid first sample does not start the stream.
  EXPECT_EQ(check(guard, {1, 10 * kMs, 11 * kMs}, 12 * kMs, false), SampleVerdict::kInvalid);
  EXPECT_FALSE(guard.hasSample());
  EXPECT_FALSE(isAccepted(SampleVerdict::kInvalid));
  ASSERT_EQ(check(guard, {2, 20 * kMs, 21 * kMs}, 22 * kMs), SampleVerdict::kAccepted);
  // Invalid wins over stale and over a fine sequence; the accepted state is untouched.
  EXPECT_EQ(check(guard, {3, 0, 1}, 10'000 * kMs, false), SampleVerdict::kInvalid);
  EXPECT_EQ(check(guard, {4, 40 * kMs, 41 * kMs}, 42 * kMs, false), SampleVerdict::kInvalid);
  EXPECT_EQ(guard.lastAcceptedMonoNs(), 22 * kMs);
  expectCounters(guard, 4, 1, 3, 0, 0);
  // Sequence 3 and 4 were never accepted, so a valid 3 is still newer.
  EXPECT_EQ(check(guard, {3, 30 * kMs, 31 * kMs}, 45 * kMs), SampleVerdict::kAccepted);
}

TEST(StreamGuard, StaleIsCountedApartFromRejections) {
  StreamGuard guard(params());
  const std::int64_t source = 1'000 * kMs;
  // Exactly max age old: still usable; one nanosecond more: stale.
  EXPECT_EQ(check(guard, {1, source, source + kMs}, source + kMaxAge), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {2, source + 10 * kMs, source + 11 * kMs}, source + 10 * kMs + kMaxAge + 1),
            SampleVerdict::kStale);
  EXPECT_FALSE(isAccepted(SampleVerdict::kStale));
  expectCounters(guard, 2, 1, 0, 1, 0);
  EXPECT_EQ(guard.lastSourceTimeNs(), source);
  EXPECT_EQ(guard.lastSourceLatencyNs(), kMaxAge);
  // A stale sample does not advance the sequence: sample 2 arriving fresh is accepted.
  EXPECT_EQ(check(guard, {2, source + 300 * kMs, source + 301 * kMs}, source + 302 * kMs), SampleVerdict::kAccepted);
}

TEST(StreamGuard, SecondWriterIsRefusedWhileTheFirstIsAlive) {
  StreamGuard guard(params());
  ASSERT_EQ(check(guard, {1, 10 * kMs, 11 * kMs}, 12 * kMs, true, 1), SampleVerdict::kAccepted);
  const auto pinned = guard.writer();
  // Another writer interleaving with the first (a second master, a forged mapper).
  for (std::uint64_t k = 2; k <= 20; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 10 * kMs;
    ASSERT_EQ(check(guard, {k, t, t + kMs}, t + 2 * kMs, true, 1), SampleVerdict::kAccepted);
    ASSERT_EQ(check(guard, {1000 + k, t + 3 * kMs, t + 4 * kMs}, t + 5 * kMs, true, 2), SampleVerdict::kSecondWriter);
  }
  EXPECT_EQ(guard.writer(), pinned);
  EXPECT_EQ(guard.counters().second_writer, 19u);
  EXPECT_EQ(guard.counters().accepted, 20u);
  EXPECT_FALSE(isAccepted(SampleVerdict::kSecondWriter));
  EXPECT_STREQ(toString(SampleVerdict::kSecondWriter), "second_writer");
}

TEST(StreamGuard, LockoutSampleFromASecondWriterChangesNothing) {
  // seq = 2^64-1 and publish time INT64_MAX used to lock the real writer out for good.
  StreamGuard guard(params());
  ASSERT_EQ(check(guard, {1, 10 * kMs, 11 * kMs}, 12 * kMs, true, 1), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {std::numeric_limits<std::uint64_t>::max(), 12 * kMs, std::numeric_limits<std::int64_t>::max()},
                  13 * kMs, true, 2),
            SampleVerdict::kFuture);
  EXPECT_EQ(check(guard, {std::numeric_limits<std::uint64_t>::max(), 12 * kMs, 13 * kMs}, 13 * kMs, true, 2),
            SampleVerdict::kSecondWriter);
  for (std::uint64_t k = 2; k <= 50; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 10 * kMs;
    ASSERT_EQ(check(guard, {k, t, t + kMs}, t + 2 * kMs, true, 1), SampleVerdict::kAccepted) << k;
  }
}

TEST(StreamGuard, FutureDatedAndInconsistentStampsAreRejected) {
  StreamGuard guard(params());
  const std::int64_t now = 3'600'000 * kMs;
  // Exactly the skew tolerance ahead: accepted (clocks of two hosts); beyond: future-dated.
  EXPECT_EQ(check(guard, {1, now, now + kSkew}, now), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {2, now + kSkew + 1, now + kSkew + 1}, now), SampleVerdict::kFuture);
  EXPECT_EQ(check(guard, {3, now + 3'600'000 * kMs, now + 3'600'000 * kMs}, now), SampleVerdict::kFuture);  // +1 h
  EXPECT_EQ(guard.counters().future, 2u);
  // A sample published before the sample it derives from is invalid.
  EXPECT_EQ(check(guard, {4, now + 10 * kMs, now + 5 * kMs}, now + 20 * kMs), SampleVerdict::kInvalid);
  // None of these advanced the sequence.
  EXPECT_EQ(check(guard, {2, now + 30 * kMs, now + 31 * kMs}, now + 32 * kMs), SampleVerdict::kAccepted);
  // Extreme stamps do not overflow anything.
  EXPECT_EQ(check(guard, {9, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min()},
                  now + 40 * kMs),
            SampleVerdict::kStale);
  EXPECT_EQ(check(guard, {9, 0, std::numeric_limits<std::int64_t>::max()}, std::numeric_limits<std::int64_t>::max()),
            SampleVerdict::kStale);
}

TEST(StreamGuard, ANewWriterTakesOverOnlyAfterTheFirstFellSilent) {
  StreamGuard guard(params());
  for (std::uint64_t k = 1; k <= 50; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 10 * kMs;
    ASSERT_EQ(check(guard, {k, t, t + kMs}, t + 2 * kMs, true, 1), SampleVerdict::kAccepted);
  }
  const std::int64_t last_arrival = 502 * kMs;
  // The writer process restarted: a new GUID, counting from 0 again. Until the old writer has
  // been silent for writer_silence_ns (monotonic), the newcomer is a second writer.
  EXPECT_EQ(check(guard, {0, last_arrival + kMs, last_arrival + kMs}, last_arrival + kSilence - kMs, true, 3),
            SampleVerdict::kSecondWriter);
  EXPECT_EQ(check(guard, {1, last_arrival + kSilence, last_arrival + kSilence}, last_arrival + kSilence, true, 3),
            SampleVerdict::kNewWriter);
  EXPECT_TRUE(isAccepted(SampleVerdict::kNewWriter));
  expectCounters(guard, 52, 51, 0, 0, 1);
  // Then the new writer's stream continues from its own sequence; the old one is now foreign.
  const std::int64_t t = last_arrival + kSilence + 10 * kMs;
  EXPECT_EQ(check(guard, {2, t, t}, t, true, 3), SampleVerdict::kAccepted);
  EXPECT_EQ(check(guard, {51, t + kMs, t + kMs}, t + kMs, true, 1), SampleVerdict::kSecondWriter);
  // A duplicate from the new writer is a duplicate.
  EXPECT_EQ(check(guard, {2, t, t}, t + 2 * kMs, true, 3), SampleVerdict::kOutOfOrder);
}

TEST(StreamGuard, SilenceIsJudgedOnTheMonotonicClock) {
  // The wall clock jumps an hour ahead (an operator setting the date): the pinned writer, still
  // sending, is not thereby "silent", and an intruder stays refused.
  StreamGuard guard(params());
  const std::int64_t hour = 3'600'000 * kMs;
  ASSERT_EQ(guard.check({1, 10 * kMs, 11 * kMs}, origin(1, 12 * kMs), 12 * kMs, true), SampleVerdict::kAccepted);
  EXPECT_EQ(guard.check({5, hour, hour}, origin(2, 20 * kMs), hour, true), SampleVerdict::kSecondWriter);
}

TEST(StreamGuard, ResetMaximaStartsANewWindow) {
  StreamGuard guard(params());
  ASSERT_TRUE(isAccepted(check(guard, {1, 0, 1 * kMs}, 9 * kMs)));  // hop 8 ms, source 9 ms
  ASSERT_TRUE(isAccepted(check(guard, {2, 10 * kMs, 11 * kMs}, 12 * kMs)));  // hop 1 ms, source 2 ms
  EXPECT_EQ(guard.maxHopLatencyNs(), 8 * kMs);
  EXPECT_EQ(guard.maxSourceLatencyNs(), 9 * kMs);
  EXPECT_EQ(guard.lastHopLatencyNs(), 1 * kMs);
  guard.resetMaxima();
  EXPECT_EQ(guard.maxHopLatencyNs(), 0);
  EXPECT_EQ(guard.maxSourceLatencyNs(), 0);
  ASSERT_TRUE(isAccepted(check(guard, {3, 20 * kMs, 23 * kMs}, 26 * kMs)));  // hop 3 ms, source 6 ms
  EXPECT_EQ(guard.maxHopLatencyNs(), 3 * kMs);
  EXPECT_EQ(guard.maxSourceLatencyNs(), 6 * kMs);
  // Rejected samples never raise the maxima.
  EXPECT_EQ(check(guard, {3, 20 * kMs, 23 * kMs}, 200 * kMs), SampleVerdict::kOutOfOrder);
  EXPECT_EQ(guard.maxHopLatencyNs(), 3 * kMs);
}

// One writer publishes 1..N every 10 ms; the network duplicates some datagrams, delays others
// (reordering), loses some, and corrupts a few. Whatever the arrival order:
//   - no sample is accepted twice, and accepted sequence numbers strictly increase;
//   - every arrival that is newer than all accepted ones and valid and fresh is accepted;
//   - the newest sample that arrives valid and fresh is always accepted (nothing newer blocks it);
//   - the counters add up: received = accepted + rejected + stale.
TEST(StreamGuard, PropertyReorderedDuplicatedStreams) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 200; ++trial) {
    struct Arrival {
      Sample sample;
      std::int64_t now_ns;
      bool valid;
    };
    std::vector<Arrival> arrivals;
    const int n = 20 + static_cast<int>(rng() % 200);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int k = 1; k <= n; ++k) {
      const std::int64_t source = static_cast<std::int64_t>(k) * 10 * kMs;
      const Sample s{static_cast<std::uint64_t>(k), source, source + kMs};
      if (uniform(rng) < 0.1) continue;  // lost
      const int copies = uniform(rng) < 0.15 ? 2 : 1;
      for (int c = 0; c < copies; ++c) {
        // Delay 0.5 ms .. 40 ms, sometimes 400 ms (then stale with a 250 ms max age).
        double delay_ms = 0.5 + 39.5 * uniform(rng);
        if (uniform(rng) < 0.03) delay_ms = 400.0;
        arrivals.push_back({s, s.publish_ns + static_cast<std::int64_t>(delay_ms * kMs), uniform(rng) > 0.05});
      }
    }
    std::stable_sort(arrivals.begin(), arrivals.end(),
                     [](const Arrival& a, const Arrival& b) { return a.now_ns < b.now_ns; });

    StreamGuard guard(params());
    std::set<std::uint64_t> accepted;
    std::uint64_t newest_accepted = 0;
    std::uint64_t newest_usable = 0;  // highest sequence that arrived valid and fresh
    for (const Arrival& a : arrivals) {
      const bool fresh = a.now_ns - a.sample.source_ns <= kMaxAge;
      const bool newer = a.sample.sequence > newest_accepted;
      const SampleVerdict verdict = check(guard, a.sample, a.now_ns, a.valid);
      ASSERT_NE(verdict, SampleVerdict::kNewWriter) << "one writer never changes";
      if (!a.valid) {
        ASSERT_EQ(verdict, SampleVerdict::kInvalid);
      } else if (!fresh) {
        ASSERT_EQ(verdict, SampleVerdict::kStale);
      } else if (newer) {
        ASSERT_EQ(verdict, SampleVerdict::kAccepted);
      } else {
        ASSERT_EQ(verdict, SampleVerdict::kOutOfOrder);
      }
      if (a.valid && fresh) newest_usable = std::max(newest_usable, a.sample.sequence);
      if (isAccepted(verdict)) {
        ASSERT_TRUE(accepted.insert(a.sample.sequence).second) << "sample accepted twice";
        ASSERT_GT(a.sample.sequence, newest_accepted);
        newest_accepted = a.sample.sequence;
        ASSERT_EQ(guard.lastSourceTimeNs(), a.sample.source_ns);
      }
    }
    if (newest_usable > 0) {
      EXPECT_EQ(newest_accepted, newest_usable);
    }
    const StreamCounters& c = guard.counters();
    EXPECT_EQ(c.received, arrivals.size());
    EXPECT_EQ(c.accepted, accepted.size());
    EXPECT_EQ(c.received, c.accepted + c.rejected + c.stale + c.future + c.second_writer);
    EXPECT_EQ(c.writer_changes, 0u);
  }
}

}  // namespace
}  // namespace teleop::station
