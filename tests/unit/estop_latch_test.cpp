// EstopLatch: an ESTOP that arrives (on the reception thread) trips the loop; the state file makes
// it survive a restart; only a RESET written after it clears it, whatever order the console's
// history replays commands in and whatever the consoles' clocks say (within the skew bound).
#include "teleop/station/estop_latch.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "teleop/transport/wall_clock.hpp"

namespace teleop::station {
namespace {

constexpr std::int64_t kSkew = 50'000'000;  // 50 ms
constexpr std::int64_t kSecond = 1'000'000'000;

struct TempDir {
  std::string path;
  TempDir()
      : path((std::filesystem::temp_directory_path() / ("estop_latch_test_" + std::to_string(::getpid())))
                 .string()) {
    std::filesystem::remove_all(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

msg::OperatorCommand command(msg::OperatorCommandKind kind, std::int64_t publish_time_ns,
                             std::uint64_t sequence = 1) {
  msg::OperatorCommand c;
  c.kind(kind);
  c.publish_time_ns(publish_time_ns);
  c.sequence_number(sequence);
  return c;
}

transport::SampleOrigin writer(std::uint8_t id) {
  transport::SampleOrigin origin;
  origin.writer_guid.fill(id);
  return origin;
}

/// An ESTOP as the station sees it: arrival hook on the reception thread, then the loop's poll.
void deliverEstop(EstopLatch& latch, const msg::OperatorCommand& estop,
                  const transport::SampleOrigin& origin) {
  EstopLatch::onOperatorCommandArrival(&latch, estop, origin);
  const std::int64_t now = transport::wallClockNs();
  latch.takeTrip(now);
  latch.noteEstop(estop, origin, now);
}

TEST(EstopLatch, AnArrivedEstopTripsOnceAndSurvivesARestartUntilAResetWrittenAfterIt) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  {
    EstopLatch latch(dir.path, "slave", kSkew, now);
    EXPECT_FALSE(latch.latchedAtStart());
    EXPECT_FALSE(latch.takeTrip(now));
    EstopLatch::onOperatorCommandArrival(&latch, command(msg::OPERATOR_ENGAGE, now), writer(1));
    EXPECT_FALSE(latch.takeTrip(now));
    EstopLatch::onOperatorCommandArrival(&latch, command(msg::OPERATOR_ESTOP, now), writer(1));
    EXPECT_TRUE(latch.takeTrip(now));
    EXPECT_FALSE(latch.takeTrip(now));
    EXPECT_TRUE(latch.latched());
    latch.persist(now);
    latch.flush();
    EXPECT_TRUE(latch.settled());
    EXPECT_TRUE(std::filesystem::exists(latch.path()));
  }
  {
    EstopLatch restarted(dir.path, "slave", kSkew, now + kSecond);  // kill -9 and start again
    EXPECT_TRUE(restarted.latchedAtStart());
    EXPECT_TRUE(restarted.latched());
    EXPECT_TRUE(restarted.takeTrip(now + kSecond));
    EXPECT_FALSE(restarted.takeTrip(now + kSecond));
    // The record kept the e-stop's time: a RESET from before it does not clear it, one after does.
    EXPECT_FALSE(restarted.resetClears(command(msg::OPERATOR_RESET, now - kSecond), writer(2)));
    EXPECT_TRUE(restarted.resetClears(command(msg::OPERATOR_RESET, now + kSecond), writer(2)));
    restarted.clear();
    restarted.flush();
    EXPECT_EQ(restarted.writeFailures(), 0u);
    EXPECT_FALSE(std::filesystem::exists(restarted.path()));
  }
  EstopLatch after_reset(dir.path, "slave", kSkew, now + 2 * kSecond);
  EXPECT_FALSE(after_reset.latchedAtStart());
  EXPECT_FALSE(after_reset.takeTrip(now + 2 * kSecond));
  // Another station's file is its own.
  EstopLatch other(dir.path, "mapper", kSkew, now);
  EXPECT_FALSE(other.latchedAtStart());
}

// The review's case: the console's history holds a RESET and an ENGAGE from one writer (the
// launcher) and an ESTOP from another (teleopctl); replayed in any order after a restart, the
// older RESET must not clear the newer e-stop.
TEST(EstopLatch, AResetFromAnotherWriterOlderThanTheEstopNeverClearsItInAnyOrder) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  const auto reset_at_1s = command(msg::OPERATOR_RESET, now - 2 * kSecond, 1);
  {
    EstopLatch latch(dir.path, "mapper", kSkew, now);
    deliverEstop(latch, command(msg::OPERATOR_ESTOP, now, 1), writer(7));
    EXPECT_FALSE(latch.resetClears(reset_at_1s, writer(3)));
    latch.persist(now);  // written by the writer thread before the latch is gone
  }
  EstopLatch restarted(dir.path, "mapper", kSkew, now + kSecond);
  restarted.takeTrip(now + kSecond);
  EXPECT_FALSE(restarted.resetClears(reset_at_1s, writer(3)));
  // The teleopctl writer's history (if it is still alive) replays its ESTOP: still latched, the
  // RESET still too old.
  deliverEstop(restarted, command(msg::OPERATOR_ESTOP, now, 1), writer(7));
  EXPECT_FALSE(restarted.resetClears(reset_at_1s, writer(3)));
  EXPECT_TRUE(restarted.resetClears(command(msg::OPERATOR_RESET, now + 2 * kSecond, 2), writer(3)));
}

TEST(EstopLatch, TheSameWritersLaterResetClearsWhateverItsClockSays) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  EstopLatch latch(dir.path, "slave", kSkew, now);
  // A console whose clock runs 10 s behind: its ESTOP counts as written skew before it arrived.
  const std::int64_t behind = now - 10 * kSecond;
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, behind, 5), writer(4));
  EXPECT_GE(latch.latchedAtNs(), now - kSkew);
  // Its RESET, stamped by the same slow clock, is ordered by the writer's sequence.
  EXPECT_TRUE(latch.resetClears(command(msg::OPERATOR_RESET, behind + 100, 6), writer(4)));
  EXPECT_FALSE(
      latch.resetClears(command(msg::OPERATOR_RESET, behind + 100, 4), writer(4)));  // older sequence
  EXPECT_FALSE(
      latch.resetClears(command(msg::OPERATOR_RESET, behind + 100, 6), writer(9)));  // another writer
}

TEST(EstopLatch, OneWritersOrderCountsOnlyWhenEveryEstopOfTheLatchIsItsAndWasSeen) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  const std::int64_t behind = now - 10 * kSecond;
  {
    EstopLatch latch(dir.path, "slave", kSkew, now);
    deliverEstop(latch, command(msg::OPERATOR_ESTOP, behind, 5), writer(4));
    deliverEstop(latch, command(msg::OPERATOR_ESTOP, now, 1), writer(8));  // a second console
    EXPECT_FALSE(latch.resetClears(command(msg::OPERATOR_RESET, behind + 100, 6), writer(4)));
  }
  std::filesystem::remove_all(dir.path);
  {
    EstopLatch latch(dir.path, "slave", kSkew, now);
    deliverEstop(latch, command(msg::OPERATOR_ESTOP, behind, 5), writer(4));
    // An ESTOP arrived (and latched) whose sample the loop never took: its writer is unknown.
    EstopLatch::onOperatorCommandArrival(&latch, command(msg::OPERATOR_ESTOP, behind + 50), writer(8));
    latch.takeTrip(now);
    EXPECT_FALSE(latch.resetClears(command(msg::OPERATOR_RESET, behind + 100, 6), writer(4)));
  }
}

TEST(EstopLatch, TheLatchTimeStaysWithinTheSkewOfArrival) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  EstopLatch latch(dir.path, "slave", kSkew, now);
  // A console an hour ahead cannot make the e-stop unclearable for an hour.
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, now + 3600 * kSecond), writer(1));
  EXPECT_LE(latch.latchedAtNs(), transport::wallClockNs() + kSkew);
  EXPECT_TRUE(
      latch.resetClears(command(msg::OPERATOR_RESET, transport::wallClockNs() + kSkew + 1), writer(2)));
  latch.clear();
  // An hour-old ESTOP (history, or a slow clock) counts as new: a RESET written half an hour
  // ago by another console is older than it.
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, now - 3600 * kSecond), writer(1));
  EXPECT_GE(latch.latchedAtNs(), now - kSkew);
  EXPECT_FALSE(latch.resetClears(command(msg::OPERATOR_RESET, now - 1800 * kSecond), writer(2)));
}

TEST(EstopLatch, AStormOfEstopsRewritesTheFileAtMostOncePerPeriod) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  EstopLatch latch(dir.path, "slave", kSkew, now);
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, now), writer(1));
  latch.persist(now);
  latch.flush();
  ASSERT_TRUE(std::filesystem::exists(latch.path()));
  std::filesystem::remove(latch.path());  // were it written again, it would be back
  for (int i = 1; i <= 100; ++i) {
    const std::int64_t t = now + i * 1'000'000;  // 100 ESTOPs in 0.1 s, each later than the last
    deliverEstop(latch, command(msg::OPERATOR_ESTOP, t, static_cast<std::uint64_t>(i + 1)), writer(1));
    latch.persist(t);
  }
  latch.flush();
  EXPECT_FALSE(std::filesystem::exists(latch.path()));
  // A period later the changed latch is written.
  latch.persist(now + EstopLatch::kRewritePeriodNs + 1);
  latch.flush();
  EXPECT_TRUE(std::filesystem::exists(latch.path()));
  // After a reset the next e-stop is written at once.
  latch.clear();
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, now + 2'000'000), writer(1));
  latch.persist(now + EstopLatch::kRewritePeriodNs + 2);
  latch.flush();
  EXPECT_TRUE(std::filesystem::exists(latch.path()));
  EXPECT_EQ(latch.writeFailures(), 0u);
}

TEST(EstopLatch, AFailedWriteIsCountedSettlesTheLatchAndIsWrittenAgainAfterThePeriod) {
  TempDir dir;
  const std::int64_t now = transport::wallClockNs();
  EstopLatch latch(dir.path, "slave", kSkew, now);
  std::filesystem::remove_all(dir.path);  // the state directory is gone under the station
  deliverEstop(latch, command(msg::OPERATOR_ESTOP, now), writer(1));
  EXPECT_FALSE(latch.settled());  // not posted yet
  latch.persist(now);
  latch.flush();
  EXPECT_EQ(latch.writeFailures(), 1u);
  EXPECT_TRUE(latch.settled());
  std::filesystem::create_directory(dir.path);
  latch.persist(now + 1'000'000);  // within the period: not yet
  latch.flush();
  EXPECT_FALSE(std::filesystem::exists(latch.path()));
  latch.persist(now + EstopLatch::kRewritePeriodNs + 1);
  latch.flush();
  EXPECT_TRUE(std::filesystem::exists(latch.path()));
  EXPECT_EQ(latch.writeFailures(), 1u);
}

TEST(EstopLatch, AnUnwritableStateDirectoryStopsStartUpNamingIt) {
  try {
    EstopLatch latch("/proc/no_such_teleop_state", "slave", kSkew, 0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/no_such_teleop_state"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop::station
