// CommandTracker: a station confirms a command only by acknowledging one of its writes in Status;
// an e-stop only by reporting ESTOPPED; a refusal is final and says why.
#include "teleop/console/command_tracker.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace teleop::console {
namespace {

using Clock = CommandTracker::Clock;

msg::StationStatus status(const std::string& name, msg::StationState state, std::uint64_t sequence,
                          std::int64_t publish_time_ns, msg::CommandResult result,
                          const std::string& note = "") {
  msg::StationStatus s;
  s.station_name(name);
  s.state(state);
  s.command_sequence(sequence);
  s.command_publish_time_ns(publish_time_ns);
  s.command_result(result);
  s.command_note(note);
  return s;
}

TEST(CommandTracker, EveryStationMustAcknowledgeThisCommandsWrite) {
  const auto t0 = Clock::now();
  CommandTracker tracker(msg::OPERATOR_ENGAGE, {"master", "mapper", "slave"}, t0);
  tracker.addWrite(7, 1000, t0);
  EXPECT_FALSE(tracker.done());
  // An old acknowledgement (another command, another console) confirms nothing.
  tracker.onStatus(status("master", msg::STATION_ENGAGED, 6, 1000, msg::COMMAND_APPLIED), t0);
  tracker.onStatus(status("master", msg::STATION_ENGAGED, 7, 999, msg::COMMAND_APPLIED), t0);
  EXPECT_EQ(tracker.stations()[0].state, CommandTracker::StationState::kWaiting);
  tracker.onStatus(status("master", msg::STATION_ENGAGED, 7, 1000, msg::COMMAND_APPLIED),
                   t0 + std::chrono::milliseconds(3));
  tracker.onStatus(status("mapper", msg::STATION_ENGAGED, 7, 1000, msg::COMMAND_NO_EFFECT), t0);
  tracker.onStatus(status("elsewhere", msg::STATION_ENGAGED, 7, 1000, msg::COMMAND_APPLIED), t0);
  EXPECT_FALSE(tracker.done());
  EXPECT_EQ(tracker.stations()[0].state, CommandTracker::StationState::kConfirmed);
  EXPECT_EQ(tracker.stations()[0].elapsed, std::chrono::milliseconds(3));
  const std::string waiting = tracker.summary(t0 + std::chrono::seconds(5));
  EXPECT_NE(waiting.find("NOT confirmed by slave after 5000.0 ms"), std::string::npos) << waiting;
  tracker.onStatus(status("slave", msg::STATION_HOLDING, 7, 1000, msg::COMMAND_APPLIED), t0);
  EXPECT_TRUE(tracker.done());
  EXPECT_TRUE(tracker.allConfirmed());
}

TEST(CommandTracker, AnEstopIsConfirmedByTheEstoppedStateOfAnyOfItsWrites) {
  const auto t0 = Clock::now();
  CommandTracker tracker(msg::OPERATOR_ESTOP, {"slave"}, t0);
  tracker.addWrite(1, 100, t0);
  tracker.addWrite(2, 200, t0 + std::chrono::milliseconds(100));  // the rewrite
  tracker.onStatus(status("slave", msg::STATION_IDLE, 2, 200, msg::COMMAND_APPLIED), t0);
  EXPECT_FALSE(tracker.done());
  tracker.onStatus(status("slave", msg::STATION_ESTOPPED, 1, 100, msg::COMMAND_APPLIED), t0);
  EXPECT_TRUE(tracker.allConfirmed());
}

TEST(CommandTracker, ARefusalIsFinalAndNamesTheReason) {
  const auto t0 = Clock::now();
  CommandTracker tracker(msg::OPERATOR_RESET, {"mapper", "slave"}, t0);
  tracker.addWrite(3, 300, t0);
  tracker.onStatus(
      status("mapper", msg::STATION_ESTOPPED, 3, 300, msg::COMMAND_REFUSED, "written before the e-stop"), t0);
  tracker.onStatus(status("mapper", msg::STATION_IDLE, 3, 300, msg::COMMAND_APPLIED),
                   t0);  // not after a refusal
  tracker.onStatus(status("slave", msg::STATION_IDLE, 3, 300, msg::COMMAND_APPLIED), t0);
  EXPECT_TRUE(tracker.done());
  EXPECT_FALSE(tracker.allConfirmed());
  EXPECT_EQ(tracker.stations()[0].state, CommandTracker::StationState::kRefused);
  const std::string text = tracker.summary(t0);
  EXPECT_NE(text.find("REFUSED by mapper (written before the e-stop)"), std::string::npos) << text;
}

TEST(CommandTracker, MergeTakesWhatAnotherConsoleHeardForTheStationsStillWaiting) {
  const auto t0 = Clock::now();
  using std::chrono::milliseconds;
  CommandTracker first(msg::OPERATOR_ESTOP, {"master", "mapper", "slave"}, t0);
  first.addWrite(1, 100, t0);
  first.onStatus(status("mapper", msg::STATION_ESTOPPED, 1, 100, msg::COMMAND_APPLIED),
                 t0 + milliseconds(40));
  // A second console joined 2 s later; the master is heard only through it.
  CommandTracker second(msg::OPERATOR_ESTOP, {"master", "mapper", "slave"}, t0 + milliseconds(2000));
  second.addWrite(1, 200, t0 + milliseconds(2000));
  second.onStatus(status("master", msg::STATION_ESTOPPED, 1, 200, msg::COMMAND_APPLIED),
                  t0 + milliseconds(2100));
  second.onStatus(status("mapper", msg::STATION_ESTOPPED, 1, 200, msg::COMMAND_APPLIED),
                  t0 + milliseconds(2050));
  first.merge(second);
  EXPECT_FALSE(first.done());  // the slave, through neither
  EXPECT_EQ(first.stations()[0].state, CommandTracker::StationState::kConfirmed);
  EXPECT_EQ(first.stations()[0].elapsed, milliseconds(2100));  // from the first console's start
  EXPECT_EQ(first.stations()[1].elapsed, milliseconds(40));    // its own, earlier confirmation kept
  EXPECT_EQ(first.stations()[2].state, CommandTracker::StationState::kWaiting);
  CommandTracker other_kind(msg::OPERATOR_RESET, {"master"}, t0);
  EXPECT_THROW(first.merge(other_kind), std::invalid_argument);
}

TEST(CommandTracker, NeedsAStation) {
  EXPECT_THROW(CommandTracker(msg::OPERATOR_ESTOP, {}), std::invalid_argument);
}

}  // namespace
}  // namespace teleop::console
