// OperatorChannel over real Fast DDS (one process, its own domain): the console's history,
// replayed to a restarted station in whatever order, never clears an e-stop written after it;
// future-dated commands are refused and counted; each command meant for the station is
// acknowledged in its Status, with the writer and sequence the console can match.
#include "teleop/station/operator_channel.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "teleop/transport/publisher.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::station {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kSkew = 50'000'000;

transport::TransportConfig makeConfig(std::uint32_t domain) {
  transport::TransportConfig config;
  config.domain_id = domain;
  config.profiles_file = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
  config.participant_profile = "teleop_participant";
  config.topic_prefix = "channel_test";
  return config;
}

struct TempDir {
  std::string path;
  TempDir()
      : path(
            (std::filesystem::temp_directory_path() / ("operator_channel_test_" + std::to_string(::getpid())))
                .string()) {
    std::filesystem::remove_all(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

/// A station's reactions, as the mapper's: ENGAGE refused while e-stopped.
struct FakeStation {
  bool estopped = false;
  bool engaged = false;
  int resets = 0;
  void onEstop() {
    estopped = true;
    engaged = false;
  }
  void onReset() {
    estopped = false;
    ++resets;
  }
  CommandReply onCommand(const msg::OperatorCommand& command) {
    if (command.kind() != msg::OPERATOR_ENGAGE) return {msg::COMMAND_NO_EFFECT, ""};
    if (estopped) return {msg::COMMAND_REFUSED, "e-stopped"};
    engaged = true;
    return {};
  }
};

msg::OperatorCommand command(msg::OperatorCommandKind kind, std::int64_t publish_time_ns,
                             std::uint64_t sequence, const std::string& target = "") {
  msg::OperatorCommand c;
  c.kind(kind);
  c.publish_time_ns(publish_time_ns);
  c.sequence_number(sequence);
  c.target_station(target);
  return c;
}

/// Polls the channel until `done` holds (true) or 10 s pass (false).
bool pollUntil(OperatorChannel& channel, FakeStation& station, const std::function<bool()>& done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < give_up) {
    channel.poll(station);
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

/// Polls for `seconds` (to let history that should change nothing arrive).
void pollFor(OperatorChannel& channel, FakeStation& station, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    channel.poll(station);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

OperatorChannel::Options mapperOptions() {
  return {std::numeric_limits<std::int64_t>::min(), /*disengage_from_any_station=*/true, kSkew};
}

class OperatorChannelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    console_participant_ = std::make_unique<transport::Participant>(makeConfig(domain()));
    launcher_ = std::make_unique<transport::Publisher<msg::OperatorCommand>>(
        *console_participant_, transport::topics::kOperatorCommand);
    teleopctl_ = std::make_unique<transport::Publisher<msg::OperatorCommand>>(
        *console_participant_, transport::topics::kOperatorCommand);
  }
  virtual std::uint32_t domain() const = 0;

  TempDir state_;
  std::unique_ptr<transport::Participant> console_participant_;
  std::unique_ptr<transport::Publisher<msg::OperatorCommand>> launcher_;   ///< one console writer
  std::unique_ptr<transport::Publisher<msg::OperatorCommand>> teleopctl_;  ///< another
};

class HistoryReplay : public OperatorChannelTest {
 protected:
  std::uint32_t domain() const override { return 225; }
};

// teleop-launch --at 1=reset --at 1.5=engage --at '3=run:teleopctl estop' --at 4=kill:mapper
// --at 5=start:mapper: the restarted mapper receives the launcher's RESET and ENGAGE and the
// ESTOP again; it must stay e-stopped and disengaged.
TEST_F(HistoryReplay, ARestartedMapperStaysEstoppedWhateverTheHistoryHolds) {
  const std::int64_t now = transport::wallClockNs();
  {
    transport::Participant station_participant(makeConfig(domain()));
    OperatorChannel channel(station_participant, state_.path, "mapper", mapperOptions());
    FakeStation mapper;
    ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_RESET, now - 2 * kSecond, 1)));
    ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_ENGAGE, now - 3 * kSecond / 2, 2)));
    ASSERT_TRUE(teleopctl_->write(command(msg::OPERATOR_ESTOP, now, 1)));
    ASSERT_TRUE(pollUntil(channel, mapper, [&] { return channel.estopped(); }));
    pollFor(channel, mapper, 0.3);
    EXPECT_TRUE(mapper.estopped);
    EXPECT_FALSE(mapper.engaged);
  }  // killed: the state file remains
  transport::Participant restarted_participant(makeConfig(domain()));
  OperatorChannel restarted(restarted_participant, state_.path, "mapper", mapperOptions());
  EXPECT_TRUE(restarted.latchedAtStart());
  FakeStation mapper;
  // The history arrives (launcher: RESET, ENGAGE; teleopctl: ESTOP), in the order DDS chooses.
  pollFor(restarted, mapper, 1.5);
  EXPECT_TRUE(restarted.estopped());
  EXPECT_TRUE(mapper.estopped);
  EXPECT_FALSE(mapper.engaged);
  EXPECT_EQ(mapper.resets, 0);
  msg::StationStatus status;
  restarted.fillStatus(status);
  EXPECT_GT(status.estop_latched_ns(), now - 2 * kSecond);
  // A RESET written now clears it; then ENGAGE works.
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_RESET, transport::wallClockNs(), 3)));
  ASSERT_TRUE(pollUntil(restarted, mapper, [&] { return !restarted.estopped(); }));
  EXPECT_EQ(mapper.resets, 1);
  restarted.flushStateFile();
  EXPECT_FALSE(std::filesystem::exists(restarted.statePath()));
}

class FutureAndAck : public OperatorChannelTest {
 protected:
  std::uint32_t domain() const override { return 226; }
};

TEST_F(FutureAndAck, AFutureDatedResetIsRefusedAndEveryCommandForTheStationIsAcknowledged) {
  transport::Participant station_participant(makeConfig(domain()));
  const std::int64_t started = transport::wallClockNs();
  OperatorChannel channel(station_participant, state_.path, "slave", {started, false, kSkew});
  FakeStation slave;
  ASSERT_TRUE(teleopctl_->write(command(msg::OPERATOR_ESTOP, transport::wallClockNs(), 1)));
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return channel.estopped(); }));
  msg::StationStatus status;
  // A console whose clock runs 10 s ahead: its RESET is refused, counted and acknowledged as such.
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_RESET, transport::wallClockNs() + 10 * kSecond, 1)));
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return channel.refusedCount() == 1; }));
  EXPECT_TRUE(channel.estopped());
  EXPECT_TRUE(channel.takeReplied());
  channel.fillStatus(status);
  EXPECT_EQ(status.command_result(), msg::COMMAND_REFUSED);
  EXPECT_EQ(status.command_sequence(), 1u);
  EXPECT_EQ(status.command_refused_count(), 1u);
  EXPECT_NE(status.command_note().to_string().find("future"), std::string::npos);
  // An ENGAGE for another station is neither applied nor acknowledged here.
  const std::int64_t engage_time = transport::wallClockNs();
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_ENGAGE, engage_time, 2, "other")));
  pollFor(channel, slave, 0.3);
  EXPECT_FALSE(channel.takeReplied());
  // A RESET now clears; the ENGAGE after it is acknowledged with its writer's sequence and time.
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_RESET, transport::wallClockNs(), 3)));
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return !channel.estopped(); }));
  const std::int64_t engage_now = transport::wallClockNs();
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_ENGAGE, engage_now, 4, "slave")));
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return slave.engaged; }));
  channel.fillStatus(status);
  EXPECT_EQ(status.command_result(), msg::COMMAND_APPLIED);
  EXPECT_EQ(status.command_sequence(), 4u);
  EXPECT_EQ(status.command_publish_time_ns(), engage_now);
  EXPECT_EQ(status.estop_latched_ns(), 0);
}

// A console's confirmed e-stop must survive the station's restart: the ESTOP is acknowledged only
// once the state file (written off the loop thread) has it, or its write failed and was counted.
class EstopAck : public OperatorChannelTest {
 protected:
  std::uint32_t domain() const override { return 198; }
};

TEST_F(EstopAck, AnEstopIsAcknowledgedOnlyOnceTheStateFileHasIt) {
  transport::Participant station_participant(makeConfig(domain()));
  OperatorChannel channel(station_participant, state_.path, "slave",
                          {transport::wallClockNs(), false, kSkew});
  FakeStation slave;
  const std::int64_t estop_time = transport::wallClockNs();
  ASSERT_TRUE(teleopctl_->write(command(msg::OPERATOR_ESTOP, estop_time, 7)));
  bool kept_when_acknowledged = false;
  ASSERT_TRUE(pollUntil(channel, slave, [&] {
    if (!channel.takeReplied()) return false;
    kept_when_acknowledged = std::filesystem::exists(channel.statePath());
    return true;
  }));
  EXPECT_TRUE(kept_when_acknowledged);
  EXPECT_TRUE(slave.estopped);
  msg::StationStatus status;
  channel.fillStatus(status);
  EXPECT_EQ(status.command_result(), msg::COMMAND_APPLIED);
  EXPECT_EQ(status.command_sequence(), 7u);
  EXPECT_EQ(status.command_publish_time_ns(), estop_time);
  EXPECT_EQ(channel.persistFailures(), 0u);
}

class EstopAckFailure : public OperatorChannelTest {
 protected:
  std::uint32_t domain() const override { return 94; }
};

TEST_F(EstopAckFailure, AnEstopWhoseStateFileCannotBeWrittenIsStillAcknowledgedAndTheFailureCounted) {
  transport::Participant station_participant(makeConfig(domain()));
  OperatorChannel channel(station_participant, state_.path, "mapper", mapperOptions());
  FakeStation mapper;
  std::filesystem::remove_all(state_.path);  // the state directory is gone under the station
  ASSERT_TRUE(teleopctl_->write(command(msg::OPERATOR_ESTOP, transport::wallClockNs(), 8)));
  ASSERT_TRUE(pollUntil(channel, mapper, [&] { return channel.takeReplied(); }));
  EXPECT_TRUE(channel.estopped());
  EXPECT_TRUE(mapper.estopped);
  EXPECT_EQ(channel.persistFailures(), 1u);
  msg::StationStatus status;
  channel.fillStatus(status);
  EXPECT_EQ(status.command_sequence(), 8u);
}

class OldHistory : public OperatorChannelTest {
 protected:
  std::uint32_t domain() const override { return 227; }
};

TEST_F(OldHistory, ASlaveIgnoresCommandsFromBeforeItsStartButLatchesAnOldEstop) {
  const std::int64_t before = transport::wallClockNs() - kSecond;
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_ENGAGE, before, 1)));
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_ESTOP, before + 1, 2)));
  transport::Participant station_participant(makeConfig(domain()));
  OperatorChannel channel(station_participant, state_.path, "slave",
                          {transport::wallClockNs(), false, kSkew});
  FakeStation slave;
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return channel.estopped(); }));
  pollFor(channel, slave, 0.3);
  EXPECT_FALSE(slave.engaged);
  // The same console's RESET, written after its ESTOP (by its sequence), clears it even though
  // that ESTOP counts as written at its arrival, later than this RESET's stamp.
  ASSERT_TRUE(launcher_->write(command(msg::OPERATOR_RESET, before + 2, 3)));
  ASSERT_TRUE(pollUntil(channel, slave, [&] { return !channel.estopped(); }));
  EXPECT_EQ(slave.resets, 1);
}

}  // namespace
}  // namespace teleop::station
