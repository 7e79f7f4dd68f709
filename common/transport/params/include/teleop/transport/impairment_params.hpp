#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "teleop/words/enum_words.hpp"

namespace teleop::transport {

/// How the per-datagram jitter is drawn around ImpairmentParams::delay_ms.
enum class JitterDistribution {
  /// Uniform on [delay_ms - jitter_ms, delay_ms + jitter_ms] (the netem convention): mean
  /// delay_ms, standard deviation jitter_ms / sqrt(3).
  kUniform,
  /// Normal with mean delay_ms and standard deviation jitter_ms, clipped to
  /// delay_ms +- 3 jitter_ms so the longest hold is bounded.
  kNormal,
};

/// Every distribution and its word in config files: the one table.
inline constexpr words::EnumWord<JitterDistribution> kJitterDistributionWords[] = {
    {JitterDistribution::kUniform, "uniform"},
    {JitterDistribution::kNormal, "normal"},
};

/// "uniform" / "normal".
inline const char* toString(JitterDistribution distribution) {
  return words::wordOf(distribution, kJitterDistributionWords);
}

/// Network impairment applied by ImpairmentTransport to every RTPS datagram a participant sends
/// (user data, discovery, heartbeats, acknowledgements): a stand-in for `tc qdisc ... netem`
/// where the kernel has no netem. Plain data (header only, below config: the deployment's
/// transport.impairment section is read into it directly); off by default. See docs/impairment.md.
///
/// Per datagram and destination, in this order: lost with probability loss_pct; else a second
/// copy is made with probability duplicate_pct; each copy independently either bypasses the delay
/// with probability reorder_pct (so it overtakes the datagrams already held) or is held for
/// delay_ms + jitter. Every delay is finally clipped at 0 ms.
struct ImpairmentParams {
  /// Off: Participant builds its transports from the XML profile unchanged.
  bool enabled = false;
  /// Mean one-way delay added to each datagram [ms], 0..kMaxDelayMs.
  double delay_ms = 0.0;
  /// Jitter [ms] >= 0: half-width of the uniform distribution, or the standard deviation of the
  /// normal one. Jitter reorders datagrams unless preserve_order is set.
  double jitter_ms = 0.0;
  JitterDistribution jitter_distribution = JitterDistribution::kUniform;
  /// Probability that a datagram is dropped [%], 0..100.
  double loss_pct = 0.0;
  /// Probability that a (not dropped) datagram is sent twice [%], 0..100.
  double duplicate_pct = 0.0;
  /// Probability that a datagram skips the delay and overtakes the held ones [%], 0..100.
  /// Needs delay_ms > 0: without a delay there is nothing to overtake.
  double reorder_pct = 0.0;
  /// True: a jittered datagram is never sent before one handed over earlier (its due time is
  /// raised to the latest due time so far), so jitter delays but does not reorder.
  bool preserve_order = false;
  /// Seed of the random generator (std::mt19937_64): equal seeds and equal datagram sequences
  /// give equal impairment decisions.
  std::uint32_t seed = 1;
  /// Datagrams held at once (preallocated slots of the lower transport's maximum message size).
  /// A datagram arriving when all are taken is dropped and counted as overflowed.
  /// ASSUMPTION: 256 covers the streams (3 x 100 Hz) plus discovery and heartbeats at delays up
  /// to several hundred ms; at most 256 x 64 KiB of address space, touched only as used.
  std::uint32_t queue_capacity = 256;

  // The bounds of the fields, declared once: validate() checks them and the parameter table
  // (transport.impairment) publishes them.
  /// Largest accepted delay_ms (and delay_ms + 3 jitter_ms): longer holds would only model a
  /// broken link, which loss_pct = 100 expresses directly. ASSUMPTION.
  static constexpr double kMaxDelayMs = 60000.0;
  /// Every probability is in 0..kMaxPct [%].
  static constexpr double kMaxPct = 100.0;
  static constexpr std::uint32_t kMinQueueCapacity = 1;
  static constexpr std::uint32_t kMaxQueueCapacity = 65536;

  /// Throws std::invalid_argument naming the first offending field ("impairment.loss_pct = 120 ...").
  void validate() const {
    checkRange("delay_ms", delay_ms, 0.0, kMaxDelayMs);
    checkRange("jitter_ms", jitter_ms, 0.0, kMaxDelayMs);
    if (delay_ms + 3.0 * jitter_ms > kMaxDelayMs) {
      throw std::invalid_argument("impairment.delay_ms + 3 * impairment.jitter_ms = " +
                           std::to_string(delay_ms + 3.0 * jitter_ms) + " exceeds " +
                           std::to_string(kMaxDelayMs) + " ms");
    }
    checkRange("loss_pct", loss_pct, 0.0, kMaxPct);
    checkRange("duplicate_pct", duplicate_pct, 0.0, kMaxPct);
    checkRange("reorder_pct", reorder_pct, 0.0, kMaxPct);
    if (reorder_pct > 0.0 && delay_ms <= 0.0) {
      throw std::invalid_argument("impairment.reorder_pct = " + std::to_string(reorder_pct) +
                           " needs impairment.delay_ms > 0: a datagram can only overtake "
                           "delayed ones");
    }
    if (queue_capacity < kMinQueueCapacity || queue_capacity > kMaxQueueCapacity) {
      throw std::invalid_argument("impairment.queue_capacity = " + std::to_string(queue_capacity) +
                           " is outside " + std::to_string(kMinQueueCapacity) + ".." +
                           std::to_string(kMaxQueueCapacity));
    }
  }

 private:
  static void checkRange(const char* name, double value, double low, double high) {
    if (!std::isfinite(value) || value < low || value > high) {
      throw std::invalid_argument(std::string("impairment.") + name + " = " + std::to_string(value) +
                           " is outside " + std::to_string(low) + ".." + std::to_string(high));
    }
  }
};

}  // namespace teleop::transport
