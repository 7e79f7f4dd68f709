// The driver plugin loader and lifecycle (common/driver): a plugin that cannot be loaded is
// refused with a message naming the file and the problem; a running plugin's failures (the
// arm's fault, stale, non-finite or miscounted measurements, a slow read, a failed write) each
// leave it inactive so that nothing more is written, until it activates again. The test plugins
// are in tests/support/driver_plugins.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

#include "faulty_arm.hpp"
#include "teleop/driver/driver_plugin.hpp"

namespace teleop::driver {
namespace {

const std::string kTestDrivers = TELEOP_TEST_DRIVER_DIR;

std::string loadError(const std::string& name_or_path, const std::vector<std::string>& dirs = {kTestDrivers}) {
  try {
    DriverPlugin::load(name_or_path, dirs);
  } catch (const DriverError& e) {
    return e.what();
  }
  return "";
}

using test::faultyArm;

/// The two-joint arm at 100 Hz, measurements at most 30 ms old, calls at most 50 ms long.
DriverSetup twoJoints(std::vector<std::pair<std::string, std::string>> params = {}) {
  DriverSetup setup = test::twoJointArm(0.01, std::move(params));
  setup.max_measurement_age = std::chrono::milliseconds(30);
  setup.max_call_time = std::chrono::milliseconds(50);
  return setup;
}

TEST(DriverPluginLoad, RefusesWhatIsNoUsablePlugin) {
  EXPECT_NE(loadError("/nonexistent/libx.so").find("/nonexistent/libx.so: no such file"), std::string::npos);
  const std::string not_found = loadError("titan_can");
  EXPECT_NE(not_found.find("no libtitan_can.so in " + kTestDrivers), std::string::npos) << not_found;
  EXPECT_NE(not_found.find("TELEOP_DRIVER_PATH"), std::string::npos) << not_found;

  const std::string garbage = (std::filesystem::temp_directory_path() / ("libgarbage_" + std::to_string(::getpid()) + ".so")).string();
  std::ofstream(garbage) << "not an ELF file\n";
  EXPECT_NE(loadError(garbage).find("cannot load"), std::string::npos) << loadError(garbage);
  std::filesystem::remove(garbage);

  EXPECT_NE(loadError("teleop_test_no_entry").find("no teleop_driver_entry symbol"), std::string::npos);
  EXPECT_NE(loadError("teleop_test_wrong_abi").find("built for driver ABI version " + std::to_string(TELEOP_DRIVER_ABI_VERSION + 1) +
                                                          ", this station speaks " +
                                                          std::to_string(TELEOP_DRIVER_ABI_VERSION)),
            std::string::npos)
      << loadError("teleop_test_wrong_abi");
  EXPECT_NE(loadError("teleop_test_incomplete").find("its table has no read function"), std::string::npos);
}

TEST(DriverPluginLoad, FindsByNameAlongThePath) {
  const auto plugin = DriverPlugin::load("teleop_test_faulty_arm", {"/nonexistent", kTestDrivers});
  EXPECT_EQ(plugin->path(), kTestDrivers + "/libteleop_test_faulty_arm.so");
  EXPECT_STREQ(plugin->api().name, "faulty_arm");
}

TEST(DriverInstance, ConfigureAndActivateFailuresCarryThePluginsText) {
  try {
    DriverInstance instance(faultyArm(), twoJoints({{"fail_configure", "1"}}));
    FAIL() << "configure should have failed";
  } catch (const DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("configure failed: the arm's controller does not answer"), std::string::npos)
        << e.what();
  }
  try {
    DriverInstance instance(faultyArm(), twoJoints({{"speed", "3"}}));
    FAIL() << "an unknown param should have failed";
  } catch (const DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown param speed"), std::string::npos) << e.what();
  }
  DriverInstance instance(faultyArm(), twoJoints({{"fail_activate", "1"}}));
  EXPECT_FALSE(instance.activate());
  EXPECT_EQ(instance.errorText(), "activate failed: brakes do not release");
  teleop_driver_state state{};
  EXPECT_EQ(instance.read(0, state), DriverStatus::kNotActive);
  const double q[2] = {0, 0};
  EXPECT_EQ(instance.write(q, 2, 0.01), DriverStatus::kNotActive);
}

TEST(DriverInstance, HealthyArmReadsWhatWasWritten) {
  DriverInstance instance(faultyArm(), twoJoints());
  ASSERT_TRUE(instance.activate());
  teleop_driver_state state{};
  ASSERT_EQ(instance.read(0, state), DriverStatus::kOk);
  EXPECT_DOUBLE_EQ(state.position[0], 0.1);
  const double q[2] = {0.3, 0.4};
  ASSERT_EQ(instance.write(q, 2, 0.01), DriverStatus::kOk);
  ASSERT_EQ(instance.read(0, state), DriverStatus::kOk);
  EXPECT_DOUBLE_EQ(state.position[1], 0.4);
  EXPECT_EQ(instance.write(q, 3, 0.01), DriverStatus::kWrongCount);
}

// Each failing read: the named status, the previous good measurement returned, nothing written
// afterwards (the write log stays as it was), and back to work only after activate().
struct FailingRead {
  std::string param;
  DriverStatus status;
  double wait_s;        ///< before the failing read
  double then_wait_s = 0;  ///< > 0: one more good read after wait_s, then this long to the failing one
};

class DriverReadFailure : public ::testing::TestWithParam<FailingRead> {};

TEST_P(DriverReadFailure, LeavesTheDriverInactiveUntilActivated) {
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("driver_writes_" + std::to_string(::getpid()) + ".log")).string();
  std::filesystem::remove(log);
  DriverInstance instance(faultyArm(), twoJoints({{GetParam().param, "0.2"}, {"recover", "1"}, {"write_log", log}}));
  ASSERT_TRUE(instance.activate());
  teleop_driver_state state{};
  ASSERT_EQ(instance.read(0, state), DriverStatus::kOk);
  const double q[2] = {0.2, 0.1};
  ASSERT_EQ(instance.write(q, 2, 0.01), DriverStatus::kOk);
  ASSERT_EQ(instance.read(0, state), DriverStatus::kOk);
  std::this_thread::sleep_for(std::chrono::duration<double>(GetParam().wait_s));
  if (GetParam().then_wait_s > 0) {
    ASSERT_EQ(instance.read(0, state), DriverStatus::kOk) << instance.errorText();
    std::this_thread::sleep_for(std::chrono::duration<double>(GetParam().then_wait_s));
  }
  EXPECT_EQ(instance.read(0, state), GetParam().status) << instance.errorText();
  EXPECT_FALSE(instance.active());
  EXPECT_DOUBLE_EQ(state.position[0], 0.2) << "not the last good measurement";
  EXPECT_EQ(instance.write(q, 2, 0.01), DriverStatus::kNotActive);
  std::ifstream written(log);
  int lines = 0;
  for (std::string line; std::getline(written, line);) ++lines;
  EXPECT_EQ(lines, 1) << "a write reached the arm after the failure";
  ASSERT_TRUE(instance.activate()) << instance.errorText();  // recover: 1
  EXPECT_EQ(instance.read(0, state), DriverStatus::kOk) << instance.errorText();
  std::filesystem::remove(log);
}

INSTANTIATE_TEST_SUITE_P(
    Failures, DriverReadFailure,
    // Each failure begins 0.2 s after activate (time enough for the good reads before it on a
    // loaded machine).
    ::testing::Values(FailingRead{"fault_after_s", DriverStatus::kArmFault, 0.25},
                      FailingRead{"nan_after_s", DriverStatus::kNonFinite, 0.25},
                      // the first measurement after 0.2 s repeated: older than 30 ms 40 ms later
                      FailingRead{"stale_after_s", DriverStatus::kStale, 0.25, 0.04},
                      FailingRead{"slow_read_after_s", DriverStatus::kOverrun, 0.25}),
    [](const ::testing::TestParamInfo<FailingRead>& param) {
      std::string name = param.param.param;
      return name.substr(0, name.find('_'));
    });

TEST(DriverInstance, ArmFaultTextAndWrongCount) {
  DriverInstance faulted(faultyArm(), twoJoints({{"fault_after_s", "0"}}));
  ASSERT_TRUE(faulted.activate());
  teleop_driver_state state{};
  EXPECT_EQ(faulted.read(0, state), DriverStatus::kArmFault);
  EXPECT_EQ(faulted.errorText(), "arm fault: hydraulic pressure lost (fault 7)");
  EXPECT_FALSE(faulted.activate()) << "without recover: 1 the arm stays in fault";
  EXPECT_EQ(faulted.errorText(), "activate failed: the arm is still in fault");

  DriverInstance miscounted(faultyArm(), twoJoints({{"wrong_count", "1"}}));
  ASSERT_TRUE(miscounted.activate());
  EXPECT_EQ(miscounted.read(0, state), DriverStatus::kWrongCount);
}

TEST(DriverInstance, FailedWriteStopsWriting) {
  DriverInstance instance(faultyArm(), twoJoints({{"fail_write_after_s", "0"}}));
  ASSERT_TRUE(instance.activate());
  const double q[2] = {0.2, 0.1};
  EXPECT_EQ(instance.write(q, 2, 0.01), DriverStatus::kFailed);
  EXPECT_EQ(instance.errorText(), "call failed: servo valve amplifier offline");
  EXPECT_EQ(instance.write(q, 2, 0.01), DriverStatus::kNotActive);
}

TEST(DriverInstance, TooManyJointsIsASetUpError) {
  DriverSetup setup = twoJoints();
  setup.joint_names.assign(TELEOP_DRIVER_MAX_JOINTS + 1, "j");
  EXPECT_THROW(DriverInstance(faultyArm(), setup), DriverError);
}

}  // namespace
}  // namespace teleop::driver
