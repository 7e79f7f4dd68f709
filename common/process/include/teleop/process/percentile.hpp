#pragma once
// The one percentile rule of the project (C++ side; the Python side is
// tools/report/recording_report/percentile.py, same rule): linear interpolation between the two
// closest ranks, rank = fraction * (n - 1) on the sorted values (Hyndman & Fan type 7, numpy's
// default). Used by teleop-launch's progress line and the latency benchmarks.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace teleop::process {

/// Percentile `fraction` (0..1) of values already sorted ascending. Not for the per-cycle path of
/// a station (callers sort first). Throws std::invalid_argument when empty or fraction is outside 0..1.
template <typename T>
double percentileOfSorted(const std::vector<T>& sorted, double fraction) {
  if (sorted.empty()) throw std::invalid_argument("percentile of no values");
  if (!(fraction >= 0.0 && fraction <= 1.0)) throw std::invalid_argument("percentile fraction outside 0..1");
  const double rank = fraction * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double low = static_cast<double>(sorted[below]);
  return low + (rank - static_cast<double>(below)) * (static_cast<double>(sorted[above]) - low);
}

/// Percentile `fraction` (0..1) of unsorted values (sorts a copy). Same rule and errors.
template <typename T>
double percentile(std::vector<T> values, double fraction) {
  std::sort(values.begin(), values.end());
  return percentileOfSorted(values, fraction);
}

}  // namespace teleop::process
