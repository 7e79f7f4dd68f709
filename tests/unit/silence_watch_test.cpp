// SilenceWatch: a tool that joined a running system knows which expected stream is silent, says
// so once when it goes silent and once when it is heard again, and rejoins with a growing wait.
#include "teleop/console/silence_watch.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace teleop::console {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
constexpr std::int64_t kS = 1'000'000'000;

SilenceWatch twoStreams(std::int64_t start_ns) {
  return SilenceWatch({{"master", "joint state", seconds(2)}, {"slave", "status", seconds(3)}}, start_ns,
                      SilenceWatch::RejoinPolicy{seconds(5), seconds(20)});
}

/// Two streams from t = 0 (twoStreams) and their indices.
class TwoStreams : public ::testing::Test {
 protected:
  SilenceWatch watch = twoStreams(0);
  const int master = watch.find("master", "joint state");
  const int slave = watch.find("slave", "status");
};

TEST(SilenceWatch, ANeverHeardStreamIsSilentOnceItsBoundHasPassedSinceTheStart) {
  SilenceWatch watch = twoStreams(100 * kS);
  EXPECT_TRUE(watch.silent(101 * kS).empty());
  const auto silent = watch.silent(102 * kS + 1);
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_EQ(silent[0].station, "master");
  EXPECT_FALSE(silent[0].ever_heard);
  EXPECT_NEAR(silent[0].for_s, 2.0, 1e-6);
  EXPECT_EQ(watch.silent(104 * kS).size(), 2u);
}

TEST_F(TwoStreams, AStreamHeardWithinItsBoundIsNotSilent) {
  ASSERT_GE(master, 0);
  ASSERT_GE(slave, 0);
  EXPECT_EQ(watch.find("mapper", "status"), -1);
  for (std::int64_t t = 0; t <= 10 * kS; t += kS) {
    watch.heard(master, t);
    watch.heard(slave, t);
    EXPECT_TRUE(watch.silent(t + kS / 2).empty()) << t;
  }
  const auto silent = watch.silent(12 * kS + 1);  // master last heard at 10 s, bound 2 s
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_TRUE(silent[0].ever_heard);
  EXPECT_NEAR(silent[0].for_s, 2.0, 1e-6);
}

TEST_F(TwoStreams, SaysOnceWhenAStreamGoesSilentAndOnceWhenItIsHeardAgain) {
  watch.heard(master, 0);
  watch.heard(slave, 0);
  EXPECT_TRUE(watch.update(kS).empty());
  auto events = watch.update(2 * kS + 1);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, SilenceWatch::Event::Kind::kWentSilent);
  EXPECT_EQ(events[0].station, "master");
  watch.heard(slave, 2 * kS + 2);
  EXPECT_TRUE(watch.update(2 * kS + 500'000'000).empty());  // still silent: said already
  watch.heard(slave, 6 * kS);
  watch.heard(master, 7 * kS);
  events = watch.update(7 * kS);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, SilenceWatch::Event::Kind::kHeardAgain);
  EXPECT_NEAR(events[0].silent_s, 7.0, 1e-6);  // last heard at 0, heard again at 7 s
  EXPECT_FALSE(events[0].first);
  EXPECT_TRUE(watch.update(7 * kS + 1).empty());
}

TEST(SilenceWatch, AStreamHeardForTheFirstTimeIsSaidSo) {
  SilenceWatch watch = twoStreams(0);
  const int slave = watch.find("slave", "status");
  EXPECT_EQ(watch.update(4 * kS).size(), 2u);  // both silent since the start
  watch.heard(slave, 6 * kS);
  const auto events = watch.update(6 * kS);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, SilenceWatch::Event::Kind::kHeardAgain);
  EXPECT_TRUE(events[0].first);
  EXPECT_NEAR(events[0].silent_s, 6.0, 1e-6);
}

TEST_F(TwoStreams, RejoinsAfterTheWaitAndWaitsTwiceAsLongEachTimeUpToTheLongest) {
  // The master is heard throughout; the slave never.
  auto tick = [&](std::int64_t t) { watch.heard(master, t); };
  std::vector<std::int64_t> rejoin_at;
  for (std::int64_t t = 0; t <= 120 * kS; t += kS / 10) {
    tick(t);
    if (watch.rejoinDue(t)) {
      rejoin_at.push_back(t / (kS / 10));
      watch.rejoined(t);
    }
  }
  // Waits 5, 10, 20, 20, 20 ... s after each join (the slave's 3 s bound passed long before).
  ASSERT_GE(rejoin_at.size(), 5u);
  EXPECT_EQ(rejoin_at[0], 50);
  EXPECT_EQ(rejoin_at[1], 150);
  EXPECT_EQ(rejoin_at[2], 350);
  EXPECT_EQ(rejoin_at[3], 550);
  EXPECT_EQ(rejoin_at[4], 750);
  EXPECT_EQ(watch.rejoins(), static_cast<int>(rejoin_at.size()));
  (void)slave;
}

TEST_F(TwoStreams, TheWaitStartsOverOnceEveryStreamIsHeard) {
  EXPECT_FALSE(watch.rejoinDue(5 * kS - 1));
  EXPECT_TRUE(watch.rejoinDue(5 * kS));
  watch.rejoined(5 * kS);  // next wait 10 s
  EXPECT_FALSE(watch.rejoinDue(14 * kS));
  watch.heard(master, 14 * kS);
  watch.heard(slave, 14 * kS);
  watch.update(14 * kS);                   // all heard: the wait is back to 5 s
  EXPECT_FALSE(watch.rejoinDue(16 * kS));  // within the bounds
  EXPECT_FALSE(watch.rejoinDue(18 * kS));  // master silent since 14 s, but for 4 s only
  EXPECT_TRUE(watch.rejoinDue(19 * kS));   // 5 s since last heard, 14 s since the join
}

TEST_F(TwoStreams, AStreamHeardRecentlyDoesNotTriggerARejoinEvenIfOthersWereSilentBefore) {
  for (std::int64_t t = 0; t <= 30 * kS; t += kS / 10) {
    watch.heard(master, t);
    watch.heard(slave, t);
    ASSERT_FALSE(watch.rejoinDue(t)) << t;
  }
}

TEST(SilenceWatch, RefusesNoStreamsAndNonPositiveBounds) {
  EXPECT_THROW(SilenceWatch({}, 0), std::invalid_argument);
  EXPECT_THROW(SilenceWatch({{"slave", "status", milliseconds(0)}}, 0), std::invalid_argument);
  EXPECT_THROW(
      SilenceWatch({{"slave", "status", seconds(1)}}, 0, SilenceWatch::RejoinPolicy{seconds(5), seconds(1)}),
      std::invalid_argument);
}

}  // namespace
}  // namespace teleop::console
