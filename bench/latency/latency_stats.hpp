#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace teleop::bench {

/// Percentiles of a set of one-way latencies [ns], reported in microseconds.
struct LatencySummary {
  std::uint64_t count = 0;
  double p50_us = 0.0;
  double p90_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  double mean_us = 0.0;
};

/// Percentiles of `latencies_ns` (sorted in place) by the project's one rule
/// (teleop/process/percentile.hpp: linear interpolation between the closest ranks). All zero when empty.
LatencySummary summarize(std::vector<std::int64_t>& latencies_ns);

/// `{"count": .., "p50_us": .., "p90_us": .., "p99_us": .., "max_us": .., "mean_us": ..}`.
nlohmann::json toJson(const LatencySummary& summary);

/// Counts the sequence numbers missing between the first and the last one seen, for a stream
/// whose writer numbers samples 1, 2, 3, ... Samples may arrive out of order; duplicates count once.
class SequenceGapCounter {
 public:
  /// Set-up: reserves room for `expected` samples so that add() does not allocate.
  explicit SequenceGapCounter(std::size_t expected) { seen_.reserve(expected); }
  void add(std::uint64_t sequence) { seen_.push_back(sequence); }
  /// Missing numbers in [first seen, last seen]. Sorts the stored numbers (after the run).
  std::uint64_t missing();

 private:
  std::vector<std::uint64_t> seen_;
};

}  // namespace teleop::bench
