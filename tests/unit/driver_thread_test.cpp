// The driver's own thread (common/driver/driver_thread.hpp) with the test plugin faulty_arm (an
// arm that is where it was last told to be, logging each write with its CLOCK_MONOTONIC time):
// the station's newest set-point reaches the arm; a fault in the thread stops every write until
// recover(), and no set-point from before the fault is written after it; a set-point the station
// stopped renewing is not written on forever; the thread's timing record counts every cycle.
// Properties are judged from the arm's own write log, not from the thread's internals.
#include "teleop/driver/driver_thread.hpp"

#include <gtest/gtest.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "faulty_arm.hpp"
#include "teleop/driver/triple_buffer.hpp"

namespace teleop::driver {
namespace {

using namespace std::chrono_literals;

struct Write {
  std::int64_t mono_ns;
  std::vector<double> q;
};

std::vector<Write> writesIn(const std::string& path) {
  std::vector<Write> writes;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    Write w{};
    fields >> w.mono_ns;
    for (double v; fields >> v;) w.q.push_back(v);
    writes.push_back(w);
  }
  return writes;
}

class DriverThreadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ = (std::filesystem::temp_directory_path() /
            ("driver_thread_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log"))
               .string();
    std::filesystem::remove(log_);
  }
  void TearDown() override { std::filesystem::remove(log_); }

  /// The two-joint arm at 500 Hz, logging its writes to log_.
  DriverSetup setup(std::vector<std::pair<std::string, std::string>> params) const {
    params.emplace_back("write_log", log_);
    return test::twoJointArm(0.002, std::move(params));
  }

  static DriverThreadSettings at500Hz() {
    DriverThreadSettings settings;
    settings.rate_hz = 500;
    settings.setpoint_max_age = 50ms;
    return settings;
  }

  std::string log_;
};

using test::faultyArm;

// Waits up to 2 s for `done`.
template <class F>
bool eventually(F done) {
  for (int i = 0; i < 2000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return done();
}

TEST(TripleBuffer, HandsOverTheNewestWholeValue) {
  struct Value {
    std::uint64_t a[16];
  };
  TripleBuffer<Value> buffer(Value{});
  Value v{};
  EXPECT_FALSE(buffer.read(v));  // nothing new yet: the initial value
  EXPECT_EQ(v.a[0], 0u);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    Value w{};
    for (std::uint64_t i = 1; i <= 200000; ++i) {
      for (auto& x : w.a) x = i;
      buffer.write(w);
    }
    done = true;
  });
  std::uint64_t last = 0, fresh = 0;
  bool torn = false, backwards = false;
  for (;;) {
    const bool writer_done = done;
    const bool is_new = buffer.read(v);
    fresh += is_new ? 1 : 0;
    for (const auto x : v.a) torn = torn || x != v.a[0];
    backwards = backwards || v.a[0] < last;
    last = v.a[0];
    if (writer_done && !is_new) break;  // nothing newer can come
  }
  writer.join();
  EXPECT_FALSE(torn) << "a value mixed from two writes";
  EXPECT_FALSE(backwards) << "an older value after a newer one";
  EXPECT_EQ(v.a[0], 200000u) << "the last write is what the reader ends with";
  EXPECT_GT(fresh, 0u);
}

TEST_F(DriverThreadTest, TheStationsNewestSetpointReachesTheArm) {
  DriverInstance instance(faultyArm(), setup({}));
  teleop_driver_state first{};
  instance.start(first);
  DriverThread thread(instance, first, at500Hz());
  const double q[2] = {0.3, -0.4};
  ASSERT_EQ(thread.write(q, 2), DriverStatus::kOk);
  teleop_driver_state state{};
  EXPECT_TRUE(eventually([&] {
    return thread.read(state) == DriverStatus::kOk && state.position[0] == 0.3 && state.position[1] == -0.4;
  })) << "measured "
      << state.position[0] << ", " << state.position[1];
  const CycleTiming timing = thread.timing();
  EXPECT_GT(timing.cycles, 0u);
  std::uint64_t binned = 0;
  for (const auto n : timing.histogram) binned += n;
  EXPECT_EQ(binned, timing.cycles);
}

TEST_F(DriverThreadTest, AFaultStopsEveryWriteAndNoOldSetpointIsWrittenAfterTheRecovery) {
  DriverInstance instance(faultyArm(), setup({{"fail_write_after_s", "0.2"}, {"recover", "1"}}));
  teleop_driver_state first{};
  instance.start(first);
  DriverThreadSettings settings = at500Hz();
  settings.setpoint_max_age = 10s;  // the old set-point is still young: only the recovery rule keeps it out
  DriverThread thread(instance, first, settings);
  const double before[2] = {0.25, 0.25};
  // The station renews its set-point every 10 ms until the thread reports the fault.
  teleop_driver_state state{};
  DriverStatus status = DriverStatus::kOk;
  for (int i = 0; i < 200 && status == DriverStatus::kOk; ++i) {
    status = thread.write(before, 2);
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(status, DriverStatus::kFailed) << "the write failure reached the station";
  EXPECT_EQ(thread.read(state), DriverStatus::kFailed);
  EXPECT_NE(thread.errorText().find("servo valve amplifier offline"), std::string::npos)
      << thread.errorText();
  const std::size_t writes_at_fault = writesIn(log_).size();
  ASSERT_GT(writes_at_fault, 0u);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(writesIn(log_).size(), writes_at_fault) << "written while in fault";
  EXPECT_EQ(thread.write(before, 2), DriverStatus::kFailed) << "a faulted thread takes no set-point";

  ASSERT_TRUE(thread.recover(2s)) << thread.errorText();
  EXPECT_EQ(thread.read(state), DriverStatus::kOk);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(writesIn(log_).size(), writes_at_fault)
      << "the set-point from before the fault was written again";
  const double after[2] = {0.5, -0.5};
  const std::int64_t new_setpoint_ns = monotonicNs();
  ASSERT_EQ(thread.write(after, 2), DriverStatus::kOk);
  ASSERT_TRUE(eventually([&] { return writesIn(log_).size() > writes_at_fault; }));
  for (const Write& w : writesIn(log_)) {
    if (w.mono_ns < new_setpoint_ns) continue;
    ASSERT_EQ(w.q.size(), 2u);
    EXPECT_EQ(w.q[0], 0.5) << "after the recovery only the new set-point is written";
    EXPECT_EQ(w.q[1], -0.5);
  }
}

TEST_F(DriverThreadTest, ASetpointTheStationStoppedRenewingIsNotWrittenOnForever) {
  DriverInstance instance(faultyArm(), setup({}));
  teleop_driver_state first{};
  instance.start(first);
  DriverThreadSettings settings = at500Hz();
  DriverThread thread(instance, first, settings);
  const double q[2] = {0.2, 0.1};
  const std::int64_t written_ns = monotonicNs();
  ASSERT_EQ(thread.write(q, 2), DriverStatus::kOk);  // then the station's loop stops
  std::this_thread::sleep_for(300ms);
  const std::vector<Write> writes = writesIn(log_);
  ASSERT_FALSE(writes.empty()) << "the set-point was never written";
  // One cycle may straddle the bound: the check and the write are microseconds apart.
  const std::int64_t bound_ns = written_ns + settings.setpoint_max_age.count() + 2'000'000 * 2;
  EXPECT_LE(writes.back().mono_ns, bound_ns)
      << "written " << static_cast<double>(writes.back().mono_ns - written_ns) / 1e6
      << " ms after the station's last set-point";
  EXPECT_EQ(thread.expiredSetpoints(), 1u);
  teleop_driver_state state{};
  EXPECT_EQ(thread.read(state), DriverStatus::kOk)
      << "an expired set-point is no fault: the arm holds on its own";
}

TEST_F(DriverThreadTest, AStaleArmFaultsTheThread) {
  DriverInstance instance(faultyArm(), setup({{"stale_after_s", "0.1"}}));
  teleop_driver_state first{};
  instance.start(first);
  DriverThread thread(instance, first, at500Hz());
  teleop_driver_state state{};
  EXPECT_TRUE(eventually([&] { return thread.read(state) == DriverStatus::kStale; }));
  EXPECT_NE(thread.errorText().find("stale"), std::string::npos) << thread.errorText();
}

TEST_F(DriverThreadTest, AHungPluginCallIsAFaultTheStationSeesAtOnce) {
  DriverInstance instance(faultyArm(), setup({{"hang_read_after_s", "0.2"}, {"recover", "1"}}));
  teleop_driver_state first{};
  instance.start(first);
  DriverThread thread(instance, first, at500Hz());
  const double q[2] = {0.3, 0.3};
  teleop_driver_state state{};
  DriverStatus status = DriverStatus::kOk;
  for (int i = 0; i < 100 && status == DriverStatus::kOk; ++i) {  // a station loop at 100 Hz
    status = thread.write(q, 2);
    if (status == DriverStatus::kOk) status = thread.read(state);
    std::this_thread::sleep_for(10ms);
  }
  // Seen within max_measurement_age + max_call_time + a period of the hang (0.1 s), while the
  // plugin's read has not returned yet (it hangs 1.5 s).
  ASSERT_EQ(status, DriverStatus::kStale) << thread.errorText();
  const std::int64_t seen_ns = monotonicNs();
  EXPECT_NE(thread.errorText().find("a plugin call that does not return"), std::string::npos)
      << thread.errorText();
  EXPECT_EQ(thread.write(q, 2), DriverStatus::kStale) << "a hung thread takes no set-point";
  const std::size_t writes_at_stall = writesIn(log_).size();
  std::this_thread::sleep_for(1700ms);  // the read returns: the thread latches the fault, writes nothing
  EXPECT_EQ(writesIn(log_).size(), writes_at_stall) << "written after the station saw the thread hung";
  EXPECT_LT(monotonicNs() - seen_ns, 3'000'000'000);
  ASSERT_TRUE(thread.recover(2s)) << thread.errorText();
  EXPECT_EQ(thread.read(state), DriverStatus::kOk) << thread.errorText();
  ASSERT_EQ(thread.write(q, 2), DriverStatus::kOk);
  EXPECT_TRUE(eventually([&] { return writesIn(log_).size() > writes_at_stall; }))
      << "no write after the RESET";
}

TEST(DriverThreadSettings, ARateOutsideItsRangeIsRefused) {
  DriverSetup s;
  s.joint_names = {"j1"};
  s.initial_position = {0};
  s.position_min = {-1};
  s.position_max = {1};
  s.velocity_max = {1};
  DriverInstance instance(faultyArm(), s);
  teleop_driver_state first{};
  instance.start(first);
  DriverThreadSettings settings;
  settings.rate_hz = 0;
  EXPECT_THROW(DriverThread(instance, first, settings), std::invalid_argument);
}

}  // namespace
}  // namespace teleop::driver
