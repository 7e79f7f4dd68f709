// EstopLatch: an ESTOP that arrives (on the reception thread) trips the loop once; the state file
// makes it survive a restart of the station until a RESET removes it; a storm of ESTOPs writes
// the file once.
#include "teleop/station/estop_latch.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace teleop::station {
namespace {

struct TempDir {
  std::string path;
  TempDir() : path((std::filesystem::temp_directory_path() / ("estop_latch_test_" + std::to_string(::getpid()))).string()) {
    std::filesystem::remove_all(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

msg::OperatorCommand command(msg::OperatorCommandKind kind) {
  msg::OperatorCommand c;
  c.kind(kind);
  return c;
}

TEST(EstopLatch, AnArrivedEstopTripsOnceAndSurvivesARestartUntilReset) {
  TempDir dir;
  {
    EstopLatch latch(dir.path, "slave");
    EXPECT_FALSE(latch.latchedAtStart());
    EXPECT_FALSE(latch.takeTrip());
    EstopLatch::onOperatorCommandArrival(&latch, command(msg::OPERATOR_ENGAGE), {});
    EXPECT_FALSE(latch.takeTrip());
    EstopLatch::onOperatorCommandArrival(&latch, command(msg::OPERATOR_ESTOP), {});
    EXPECT_TRUE(latch.takeTrip());
    EXPECT_FALSE(latch.takeTrip());
    ASSERT_TRUE(latch.persistEstop());
    EXPECT_TRUE(std::filesystem::exists(latch.path()));
  }
  {
    EstopLatch restarted(dir.path, "slave");  // kill -9 and start again
    EXPECT_TRUE(restarted.latchedAtStart());
    EXPECT_TRUE(restarted.takeTrip());
    EXPECT_FALSE(restarted.takeTrip());
    EXPECT_TRUE(restarted.persistReset());
    EXPECT_FALSE(std::filesystem::exists(restarted.path()));
  }
  EstopLatch after_reset(dir.path, "slave");
  EXPECT_FALSE(after_reset.latchedAtStart());
  EXPECT_FALSE(after_reset.takeTrip());
  // Another station's file is its own.
  EstopLatch other(dir.path, "mapper");
  EXPECT_FALSE(other.latchedAtStart());
}

TEST(EstopLatch, AStormOfEstopsWritesTheFileOnce) {
  TempDir dir;
  EstopLatch latch(dir.path, "slave");
  ASSERT_TRUE(latch.persistEstop());
  std::filesystem::remove(latch.path());  // were it written again, it would be back
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(latch.persistEstop());
  EXPECT_FALSE(std::filesystem::exists(latch.path()));
  // After a reset the next e-stop is written again.
  EXPECT_TRUE(latch.persistReset());
  ASSERT_TRUE(latch.persistEstop());
  EXPECT_TRUE(std::filesystem::exists(latch.path()));
}

TEST(EstopLatch, AnUnwritableStateDirectoryStopsStartUpNamingIt) {
  try {
    EstopLatch latch("/proc/no_such_teleop_state", "slave");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/no_such_teleop_state"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop::station
