// The one percentile rule (teleop/process/percentile.hpp): linear interpolation between the
// closest ranks. The Python definition (tools/report/recording_report/percentile.py) is tested
// against the same values in tests/report/test_percentile.py.
#include "teleop/process/percentile.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace {

using teleop::process::percentile;
using teleop::process::percentileOfSorted;

TEST(Percentile, InterpolatesBetweenClosestRanks) {
  const std::vector<double> values = {4.0, 1.0, 3.0, 2.0};  // sorted: 1 2 3 4, rank = p * 3
  EXPECT_DOUBLE_EQ(percentile(values, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(values, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile(values, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(percentile(values, 1.0), 4.0);
}

TEST(Percentile, OddCountMedianIsTheMiddleValue) {
  const std::vector<std::int64_t> values = {50, 10, 40, 20, 30};
  EXPECT_DOUBLE_EQ(percentile(values, 0.5), 30.0);
  // rank 0.99 * 4 = 3.96: 40 + 0.96 * (50 - 40)
  EXPECT_DOUBLE_EQ(percentile(values, 0.99), 49.6);
}

TEST(Percentile, OneValueIsEveryPercentile) {
  EXPECT_DOUBLE_EQ(percentileOfSorted(std::vector<int>{7}, 0.0), 7.0);
  EXPECT_DOUBLE_EQ(percentileOfSorted(std::vector<int>{7}, 0.99), 7.0);
}

TEST(Percentile, RefusesNoValuesAndFractionsOutsideZeroToOne) {
  EXPECT_THROW(percentile(std::vector<double>{}, 0.5), std::invalid_argument);
  EXPECT_THROW(percentile(std::vector<double>{1.0}, 1.5), std::invalid_argument);
  EXPECT_THROW(percentile(std::vector<double>{1.0}, -0.1), std::invalid_argument);
}

}  // namespace
