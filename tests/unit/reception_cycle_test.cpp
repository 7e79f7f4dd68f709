// A station's cycle on the reception thread (station::ReceptionCycle, Subscriber::setArrivalCycle):
// one cycle at a time, the reception thread never waits for the loop, nothing runs after stop(),
// and a sample the arrival cycle leaves reaches the loop. DDS domain 206.
#include "teleop/station/reception_cycle.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop {
namespace {

using station::ReceptionCycle;

TEST(ReceptionCycle, TheReceptionTurnIsRefusedWhileTheLoopHoldsTheCycle) {
  ReceptionCycle cycle;
  {
    const auto loop = cycle.loopTurn();
    bool taken = true;
    std::thread reception([&] { taken = cycle.tryReceptionTurn().owns_lock(); });
    reception.join();  // returns at once: the reception thread does not wait
    EXPECT_FALSE(taken);
  }
  EXPECT_TRUE(cycle.tryReceptionTurn().owns_lock());
}

TEST(ReceptionCycle, StopWaitsForTheReceptionCycleInProgressAndRefusesLaterOnes) {
  ReceptionCycle cycle;
  std::atomic<bool> started{false};
  std::atomic<bool> finished{false};
  std::thread reception([&] {
    const auto turn = cycle.tryReceptionTurn();
    ASSERT_TRUE(turn.owns_lock());
    started = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    finished = true;
  });
  while (!started) std::this_thread::yield();
  cycle.stop();
  EXPECT_TRUE(finished) << "stop() returned while a reception cycle still ran";
  reception.join();
  EXPECT_FALSE(cycle.tryReceptionTurn().owns_lock());
  EXPECT_TRUE(cycle.loopTurn().owns_lock());  // the loop still gets its turn
}

transport::TransportConfig config() {
  transport::TransportConfig c;
  c.domain_id = 206;
  c.profiles_file = std::string(TELEOP_SOURCE_DIR) + "/config/dds/profiles.xml";
  c.participant_profile = "teleop_participant";
  c.topic_prefix = "teleop";
  return c;
}

/// Writes samples until `done` holds or 20 s pass (best-effort: samples before the match are lost).
bool writeUntil(transport::Publisher<msg::JointState>& out, const std::function<bool()>& done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  msg::JointState sample;
  sample.station_id("master");
  sample.position(std::vector<double>(7, 0.1));
  std::uint64_t sequence = 0;
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    sample.sequence_number(++sequence);
    out.write(sample);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

/// The arrival cycle under test: takes the samples on the reception thread, or leaves them.
struct Station {
  transport::Subscriber<msg::JointState>* in = nullptr;
  ReceptionCycle cycle;
  bool handle = true;
  std::atomic<int> handled{0};

  static bool onArrival(void* self) {
    auto& station = *static_cast<Station*>(self);
    const auto turn = station.cycle.tryReceptionTurn();
    if (!turn.owns_lock() || !station.handle) return false;
    msg::JointState sample;
    while (station.in->take(sample)) ++station.handled;
    return true;
  }
};

/// A station with its arrival cycle on one loopback topic.
class Loopback : public ::testing::Test {
 protected:
  void SetUp() override {
    station.in = &in;
    in.setArrivalCycle(&Station::onArrival, &station);
  }
  void TearDown() override { in.setArrivalCycle(nullptr, nullptr); }

  Station station;  // first: outlives the subscriber's reception threads
  transport::Participant participant{config()};
  transport::Publisher<msg::JointState> out{participant, transport::topics::kMasterJointState};
  transport::Subscriber<msg::JointState> in{participant, transport::topics::kMasterJointState};
};

// In one process Fast DDS delivers on the writer's thread (intra-process delivery); between
// processes, as between the stations, on its reception thread. Either way the arrival cycle runs
// where the sample is delivered, before any loop sees it.
TEST_F(Loopback, SamplesAreHandledWhereTheyAreDeliveredAndNoneIsLeftForTheLoop) {
  ASSERT_TRUE(writeUntil(out, [&] { return station.handled >= 20; }));
  // Everything received is taken where it arrived, nothing is left for the loop.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (in.receivedCount() != static_cast<std::uint64_t>(station.handled) &&
         std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(in.receivedCount(), static_cast<std::uint64_t>(station.handled));
  msg::JointState left;
  EXPECT_FALSE(in.take(left));
}

TEST_F(Loopback, ASampleTheArrivalCycleLeavesWakesTheLoop) {
  station.handle = false;  // as when the loop holds the cycle
  std::atomic<bool> woken{false};
  std::thread loop(
      [&] { woken = in.waitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(20)); });
  ASSERT_TRUE(writeUntil(out, [&] { return in.receivedCount() > 0; }));
  loop.join();
  EXPECT_TRUE(woken) << "a sample left in the mailbox did not wake the loop's waitUntil()";
  EXPECT_EQ(station.handled, 0);
  msg::JointState sample;
  EXPECT_TRUE(in.take(sample));
}

TEST_F(Loopback, WhileTheLoopHoldsTheCycleArrivalsWaitForTheLoop) {
  {
    const auto loop = station.cycle.loopTurn();
    const std::uint64_t before = in.receivedCount();
    ASSERT_TRUE(writeUntil(out, [&] { return in.receivedCount() > before + 3; }));
    EXPECT_EQ(station.handled, 0) << "a reception cycle ran while the loop held the cycle";
    EXPECT_TRUE(in.waitUntil(std::chrono::steady_clock::now()));  // left for the loop
  }
}

}  // namespace
}  // namespace teleop
