#include "latency_stats.hpp"

#include <algorithm>
#include <numeric>

#include "teleop/process/percentile.hpp"

namespace teleop::bench {

LatencySummary summarize(std::vector<std::int64_t>& latencies_ns) {
  LatencySummary summary;
  if (latencies_ns.empty()) return summary;
  std::sort(latencies_ns.begin(), latencies_ns.end());
  const std::size_t n = latencies_ns.size();
  // The project's one percentile rule (linear interpolation between the closest ranks).
  auto rank = [&](double p) { return teleop::process::percentileOfSorted(latencies_ns, p) * 1e-3; };
  summary.count = n;
  summary.p50_us = rank(0.50);
  summary.p90_us = rank(0.90);
  summary.p99_us = rank(0.99);
  summary.max_us = static_cast<double>(latencies_ns.back()) * 1e-3;
  const double sum = std::accumulate(latencies_ns.begin(), latencies_ns.end(), 0.0,
                                     [](double acc, std::int64_t v) { return acc + static_cast<double>(v); });
  summary.mean_us = sum / static_cast<double>(n) * 1e-3;
  return summary;
}

nlohmann::json toJson(const LatencySummary& s) {
  return {{"count", s.count},   {"p50_us", s.p50_us}, {"p90_us", s.p90_us},
          {"p99_us", s.p99_us}, {"max_us", s.max_us}, {"mean_us", s.mean_us}};
}

std::uint64_t SequenceGapCounter::missing() {
  if (seen_.empty()) return 0;
  std::sort(seen_.begin(), seen_.end());
  seen_.erase(std::unique(seen_.begin(), seen_.end()), seen_.end());
  return (seen_.back() - seen_.front() + 1) - seen_.size();
}

}  // namespace teleop::bench
