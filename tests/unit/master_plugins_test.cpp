// The master's built-in driver plugins through the loader (teleop_master_sim, teleop_master_replay
// in build/lib/teleop/drivers) as the master station makes them (makeMasterDriver): the sim holds
// its start until the ENGAGE, plays the scenario one step per read, says when it has finished and
// writes its log when it ends; the replay plays a CSV by time; bad params and files are refused
// with the plugin's text at set-up.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "master_drivers.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop::master {
namespace {

const std::string kSource = TELEOP_SOURCE_DIR;

struct MasterPlugins : ::testing::Test {
  MasterPlugins()
      : deployment(config::loadDeployment(kSource + "/config/deployments/local_open.yaml")),
        robot(config::loadRobotConfig(deployment.master_robot_file)),
        folder(std::filesystem::temp_directory_path() / ("master_plugins_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(folder);
  }
  ~MasterPlugins() override { std::filesystem::remove_all(folder); }

  std::string error(const config::MasterStationConfig& config, const MasterRun& run) {
    try {
      makeMasterDriver(config, robot, run);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  config::DeploymentConfig deployment;
  config::RobotConfig robot;
  std::filesystem::path folder;
};

TEST_F(MasterPlugins, SimHoldsUntilEngagedPlaysItsScenarioAndWritesItsLog) {
  const MasterRun run{kSource + "/config/scenarios/demo.yaml", (folder / "log").string()};
  {
    auto driver = makeMasterDriver(deployment.master, robot, run);
    EXPECT_STREQ(driver->instance().plugin().api().name, "sim");
    const Eigen::Index n = robot.model.jointCount();
    kin::JointVector q(n), qdot(n), q_start(n);
    ASSERT_TRUE(driver->read(0, q_start, qdot));
    for (int i = 0; i < 10; ++i) {
      ASSERT_TRUE(driver->read(0, q, qdot));
      EXPECT_EQ(q, q_start) << "moved before the ENGAGE";
    }
    driver->start(1);
    int reads = 0;
    while (!driver->finished() && reads < 5000) {
      ASSERT_TRUE(driver->read(0, q, qdot)) << driver->faultText();
      driver->prepareNext();
      ++reads;
    }
    EXPECT_TRUE(driver->finished());
    // demo.yaml: 0.5 s hold + four 2 s legs at 10 ms steps.
    EXPECT_NEAR(reads, 950, 2);
    EXPECT_GT((q - q_start).norm(), 0.01) << "the sim did not move";
  }
  std::ifstream log(folder / "log" / "master_desired.csv");
  ASSERT_TRUE(log) << "no log at the end";
  int rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_GT(rows, 900);
}

TEST_F(MasterPlugins, ReplayPlaysTheRecordingByTime) {
  const std::string csv = (folder / "replay.csv").string();
  {
    std::ofstream out(csv);
    out << "t_ns,seq,q1,q2,q3,q4,q5,q6,q7\n";
    for (int k = 0; k < 5; ++k) {
      out << 1000000000LL + k * 10000000LL << ',' << k;
      for (int j = 0; j < 7; ++j) out << ',' << robot.initial_q[j] + (j == 0 ? 0.01 * k : 0.0);
      out << '\n';
    }
  }
  config::MasterStationConfig config = deployment.master;
  config.driver = "replay";
  config.replay_file = csv;
  auto driver = makeMasterDriver(config, robot, {});
  EXPECT_STREQ(driver->instance().plugin().api().name, "replay");
  kin::JointVector q(7), qdot(7);
  const auto wall_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  driver->start(wall_ns());
  ASSERT_TRUE(driver->read(wall_ns(), q, qdot)) << driver->faultText();
  EXPECT_NEAR(q[0], robot.initial_q[0], 1e-12) << "not the first row at the start";
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  ASSERT_TRUE(driver->read(wall_ns(), q, qdot)) << driver->faultText();
  EXPECT_NEAR(q[0], robot.initial_q[0] + 0.04, 1e-12) << "not the last row after its time";
  EXPECT_TRUE(driver->finished());
}

TEST_F(MasterPlugins, BadParamsAndFilesAreRefusedAtSetUp) {
  EXPECT_NE(error(deployment.master, {}).find("the sim driver needs --scenario FILE"), std::string::npos);
  const std::string bad_scenario = (folder / "bad.yaml").string();
  std::ofstream(bad_scenario) << "name: x\nsegments: 3\n";
  const std::string text = error(deployment.master, {bad_scenario, ""});
  EXPECT_NE(text.find("driver sim ("), std::string::npos) << text;
  EXPECT_NE(text.find("configure failed: " + bad_scenario), std::string::npos) << text;

  config::MasterStationConfig config = deployment.master;
  config.driver = "replay";
  config.replay_file = (folder / "missing.csv").string();
  EXPECT_NE(error(config, {}).find("configure failed"), std::string::npos) << error(config, {});

  config.driver = "plugin";
  config.driver_plugin = "no_such_master";
  EXPECT_NE(error(config, {}).find("no libno_such_master.so"), std::string::npos);
}

}  // namespace
}  // namespace teleop::master
