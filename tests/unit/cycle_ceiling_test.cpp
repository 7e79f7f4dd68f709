// The slave's rate ceiling: bunched cycles pass up to the burst, a flood gets the rate and no more.
#include "teleop/station/cycle_ceiling.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace {

using teleop::station::CycleCeiling;
using Clock = CycleCeiling::Clock;
using std::chrono::microseconds;

/// Offers a cycle every `spacing` for `span` from `start`; returns how many ran.
int offer(CycleCeiling& ceiling, Clock::time_point start, Clock::duration spacing, Clock::duration span) {
  int ran = 0;
  for (Clock::time_point t = start; t < start + span; t += spacing) {
    if (ceiling.allows(t)) {
      ceiling.consume(t);
      ++ran;
    }
  }
  return ran;
}

TEST(CycleCeiling, AFloodGetsTheRateAndTheBurstNoMore) {
  for (const int burst : {1, 3, 10}) {
    CycleCeiling ceiling(2000.0, burst);
    // 1 s of offers every microsecond: 2000 cycles at the ceiling plus the first burst.
    const int ran = offer(ceiling, Clock::time_point(std::chrono::seconds(100)), microseconds(1),
                          std::chrono::seconds(1));
    EXPECT_LE(ran, 2000 + burst) << "burst " << burst;
    EXPECT_GE(ran, 2000) << "burst " << burst;
  }
}

TEST(CycleCeiling, BunchedCyclesUnderTheRateAllRun) {
  // 1 kHz on average, but in pairs 50 us apart (a late wake-up and its on-time successor).
  CycleCeiling ceiling(2000.0, 3);
  Clock::time_point t(std::chrono::seconds(5));
  int ran = 0;
  for (int pair = 0; pair < 500; ++pair, t += microseconds(2000)) {
    for (const Clock::time_point at : {t, t + microseconds(50)}) {
      ASSERT_TRUE(ceiling.allows(at)) << "pair " << pair;
      ceiling.consume(at);
      ++ran;
    }
  }
  EXPECT_EQ(ran, 1000);
}

TEST(CycleCeiling, BurstOneIsAMinimumInterval) {
  CycleCeiling ceiling(1000.0, 1);
  const Clock::time_point t0(std::chrono::seconds(7));
  ASSERT_TRUE(ceiling.allows(t0));
  ceiling.consume(t0);
  EXPECT_FALSE(ceiling.allows(t0 + microseconds(999)));
  EXPECT_TRUE(ceiling.allows(t0 + microseconds(1000)));
  EXPECT_EQ(ceiling.earliest(), t0 + microseconds(1000));
}

TEST(CycleCeiling, IdleTimeDoesNotBankMoreThanTheBurst) {
  CycleCeiling ceiling(1000.0, 3);
  const Clock::time_point t0(std::chrono::seconds(9));
  ceiling.consume(t0);
  // After 10 s idle, a flood: exactly the burst at once, then one per period.
  const Clock::time_point t1 = t0 + std::chrono::seconds(10);
  EXPECT_EQ(offer(ceiling, t1, microseconds(1), microseconds(100)), 3);
  EXPECT_EQ(offer(ceiling, t1 + microseconds(100), microseconds(1), microseconds(2000)), 2);
}

}  // namespace
