// The three station shells built and driven in one process (docs/architecture.md, "Station
// shells"): each from its own params, its robots and an injected driver (fakes here), on real
// Fast DDS participants in a private domain without security. Checks the behaviour a user runs:
// engaged, the slave's end effector follows the master's displacement through eq 4.3 (C and the
// base rotation of the deployment); e-stopped, the slave's set-point holds while the master moves
// on; stop() ends every run() with exit code 0.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "mapper_node.hpp"
#include "master_station.hpp"
#include "slave_station.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/console/operator_console.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/process/transport_config_reader.hpp"

namespace teleop {
namespace {

constexpr int kDomain = 231;
const std::vector<std::string> kStations = {"master", "mapper", "slave"};

/// The master arm: joint 1 moves toward `target_offset` [rad] from its start at 0.1 rad/s once
/// engaged (the test moves the target).
class FakeMasterDriver : public master::MasterDriver {
 public:
  explicit FakeMasterDriver(kin::JointVector q_start) : q_start_(std::move(q_start)), q_(q_start_) {}
  void start(std::int64_t) override { started_ = true; }
  bool read(std::int64_t, kin::JointVector& q, kin::JointVector& qdot) override {
    const double step = 0.1 * 0.01;  // 0.1 rad/s at the master's 100 Hz
    if (started_) {
      const double target = q_start_[0] + target_offset.load();
      q_[0] += std::clamp(target - q_[0], -step, step);
    }
    q = q_;
    qdot.setZero(q_.size());
    std::lock_guard<std::mutex> lock(mutex_);
    published_ = q_;
    return true;
  }
  bool finished() const override { return false; }
  kin::JointVector published() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_;
  }
  std::atomic<double> target_offset{0.0};

 private:
  kin::JointVector q_start_, q_;
  bool started_ = false;
  mutable std::mutex mutex_;
  kin::JointVector published_ = q_start_;
};

/// The slave arm: where it is told to be, at once (the seed's kinematic simulation).
class FakeSlaveDriver : public slave::SlaveDriver {
 public:
  explicit FakeSlaveDriver(kin::JointVector q_start) : q_(std::move(q_start)) {}
  bool command(const kin::JointVector& q_setpoint, double) override {
    std::lock_guard<std::mutex> lock(mutex_);
    q_ = q_setpoint;
    return true;
  }
  bool read(kin::JointVector& q, kin::JointVector& qdot) override {
    std::lock_guard<std::mutex> lock(mutex_);
    q = q_;
    qdot.setZero(q_.size());
    return true;
  }
  kin::JointVector position() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return q_;
  }

 private:
  mutable std::mutex mutex_;
  kin::JointVector q_;
};

Eigen::Vector3d eePosition(const kin::ChainModel& model, const kin::JointVector& q) {
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  return data.base_T_ee().translation();
}

class StationShells : public ::testing::Test {
 protected:
  StationShells()
      : deployment_(
            config::loadDeployment(std::string(TELEOP_SOURCE_DIR) + "/config/deployments/local_open.yaml")),
        master_robot_(config::loadRobotConfig(deployment_.master_robot_file)),
        slave_robot_(config::loadRobotConfig(deployment_.slave_robot_file)),
        state_root_(std::filesystem::temp_directory_path() /
                    ("station_shells_test_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(state_root_);
  }
  void TearDown() override { std::filesystem::remove_all(state_root_); }

  transport::TransportConfig transportOf(const std::string& name) const {
    process::TransportOverrides overrides;
    overrides.domain_id = kDomain;
    overrides.topic_prefix = "shell_test";
    return process::readTransportConfig(deployment_, overrides, name);
  }
  std::string stateDir(const std::string& name) const { return (state_root_ / name).string(); }

  config::DeploymentConfig deployment_;
  config::RobotConfig master_robot_, slave_robot_;
  std::filesystem::path state_root_;
};

/// Polls the console until `done()` or `seconds` passed; the result of done().
template <class Done>
bool waitFor(console::OperatorConsole& console, double seconds, Done&& done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    console.pollStatus();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

TEST_F(StationShells, FollowInOneProcessAndHoldOnEstop) {
  auto master_driver = std::make_unique<FakeMasterDriver>(master_robot_.initial_q);
  auto slave_driver = std::make_unique<FakeSlaveDriver>(slave_robot_.initial_q);
  FakeMasterDriver& master_arm = *master_driver;
  FakeSlaveDriver& slave_arm = *slave_driver;

  slave::SlaveStation slave(deployment_.slave, slave_robot_, std::move(slave_driver), transportOf("slave"),
                            "slave", stateDir("slave"));
  mapper::MapperNode mapper(deployment_.mapper, master_robot_, slave_robot_, transportOf("mapper"), "mapper",
                            stateDir("mapper"));
  master::MasterStation master(deployment_.master, master_robot_, std::move(master_driver),
                               transportOf("master"), "master", stateDir("master"), false);
  int slave_code = -1, mapper_code = -1, master_code = -1;
  std::thread slave_thread([&] { slave_code = slave.run(); });
  std::thread mapper_thread([&] { mapper_code = mapper.run(); });
  std::thread master_thread([&] { master_code = master.run(); });

  transport::Participant console_participant(transportOf("console"));
  console::OperatorConsole console(console_participant);
  const auto state_of = [&](const std::string& name) {
    const auto& statuses = console.lastStatus();
    const auto it = statuses.find(name);
    return it == statuses.end() ? msg::STATION_FAULT : it->second.state();
  };
  const auto engaged = [&](const std::string& name) { return state_of(name) == msg::STATION_ENGAGED; };

  // The launcher's order: slave and mapper first; the master once the mapper has anchored.
  const Eigen::Vector3d master_p0 = eePosition(master_robot_.model, master_arm.published());
  const Eigen::Vector3d slave_p0 = eePosition(slave_robot_.model, slave_arm.position());
  EXPECT_TRUE(
      console.command(msg::OPERATOR_ENGAGE, {"slave"}, std::chrono::seconds(10), "slave").allConfirmed());
  EXPECT_TRUE(
      console.command(msg::OPERATOR_ENGAGE, {"mapper"}, std::chrono::seconds(10), "mapper").allConfirmed());
  EXPECT_TRUE(waitFor(console, 10.0, [&] { return engaged("mapper"); })) << "the mapper never anchored";
  EXPECT_TRUE(
      console.command(msg::OPERATOR_ENGAGE, {"master"}, std::chrono::seconds(10), "master").allConfirmed());

  // 0.1 rad of the master's base joint (1 s at its speed), then time for the slave to settle.
  master_arm.target_offset = 0.1;
  waitFor(console, 3.0, [] { return false; });
  const Eigen::Vector3d master_dp = eePosition(master_robot_.model, master_arm.published()) - master_p0;
  const Eigen::Vector3d slave_dp = eePosition(slave_robot_.model, slave_arm.position()) - slave_p0;
  const mapping::MappingParams& mapping = deployment_.mapper.mapping;
  const Eigen::Vector3d expected_dp =
      mapping.scale_translation * (mapping.slave_base_R_master_base * master_dp);
  ASSERT_GT(master_dp.norm(), 0.02) << "the master did not move";
  EXPECT_LT((slave_dp - expected_dp).norm(), 0.0005)
      << "slave moved " << slave_dp.transpose() << ", eq 4.3 says " << expected_dp.transpose();

  // E-stopped: every station confirms, and the slave's set-point holds while the master moves on.
  EXPECT_TRUE(console.command(msg::OPERATOR_ESTOP, kStations, std::chrono::seconds(5)).allConfirmed());
  const kin::JointVector slave_q_at_estop = slave_arm.position();
  const kin::JointVector master_q_at_estop = master_arm.published();
  master_arm.target_offset = 0.2;
  waitFor(console, 1.5, [] { return false; });
  EXPECT_GT((master_arm.published() - master_q_at_estop).norm(), 0.05) << "the master did not move on";
  EXPECT_LT((slave_arm.position() - slave_q_at_estop).cwiseAbs().maxCoeff(), 1e-12)
      << "the slave moved after the e-stop was confirmed";
  EXPECT_EQ(state_of("slave"), msg::STATION_ESTOPPED);

  master.stop();
  mapper.stop();
  slave.stop();
  master_thread.join();
  mapper_thread.join();
  slave_thread.join();
  EXPECT_EQ(master_code, 0);
  EXPECT_EQ(mapper_code, 0);
  EXPECT_EQ(slave_code, 0);
}

}  // namespace
}  // namespace teleop
