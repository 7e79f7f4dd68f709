// Real-time settings of a station (<station>.realtime): read from the deployment file, applied to
// the calling thread, and each one the process may not use reported instead of failing.
#include "teleop/process/realtime.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "teleop/config/config_error.hpp"
#include "teleop/config/deployment_config.hpp"

namespace teleop {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;

/// A deployment built on tests/data/minimal_deployment.yaml with `changes` (YAML text) over it.
config::DeploymentConfig deploymentWith(const std::string& changes) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("teleop_realtime_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "base: " << kSourceDir << "/tests/data/minimal_deployment.yaml\n" << changes;
  struct Remove {
    std::filesystem::path p;
    ~Remove() { std::filesystem::remove(p); }
  } remove{path};
  return config::loadDeployment(path.string());
}

std::string errorOf(const std::string& changes) {
  try {
    (void)deploymentWith(changes);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RealtimeSettings, AbsentMeansTheProcessIsLeftAsTheOsStartsIt) {
  const config::DeploymentConfig d = config::loadDeployment(kSourceDir + "/config/deployments/local.yaml");
  for (const config::RealtimeSettings* r : {&d.master.realtime, &d.mapper.realtime, &d.slave.realtime}) {
    EXPECT_EQ(r->priority, 0);
    EXPECT_TRUE(r->cpus.empty());
    EXPECT_FALSE(r->lock_memory);
  }
}

TEST(RealtimeSettings, EachStationReadsItsOwnSection) {
  const config::DeploymentConfig d = deploymentWith(
      "slave_station:\n  realtime: {priority: 20, cpus: [1, 0], lock_memory: true}\n"
      "mapper:\n  realtime: {priority: 10}\n");
  EXPECT_EQ(d.slave.realtime.priority, 20);
  EXPECT_EQ(d.slave.realtime.cpus, (std::vector<int>{1, 0}));
  EXPECT_TRUE(d.slave.realtime.lock_memory);
  EXPECT_EQ(d.mapper.realtime.priority, 10);
  EXPECT_TRUE(d.mapper.realtime.cpus.empty());
  EXPECT_EQ(d.master.realtime.priority, 0);
}

TEST(RealtimeSettings, OutOfRangeValuesStopStartUpNamingTheKey) {
  const std::string priority = errorOf("slave_station:\n  realtime: {priority: 99}\n");
  EXPECT_NE(priority.find("key 'slave_station.realtime.priority': value 99 is out of range"),
            std::string::npos)
      << priority;
  const std::string cpu = errorOf("mapper:\n  realtime: {cpus: [0, -1]}\n");
  EXPECT_NE(cpu.find("key 'mapper.realtime.cpus[1]'"), std::string::npos) << cpu;
  const std::string typo = errorOf("master_station:\n  realtime: {prio: 5}\n");
  EXPECT_NE(typo.find("unknown key"), std::string::npos) << typo;
}

/// The scheduling policy, CPU count and warnings of a fresh thread after applyRealtime.
struct Applied {
  int policy = -1;
  int cpu_count = 0;
  bool on_cpu0 = false;
  std::vector<std::string> warnings;
};

Applied applyInThread(const config::RealtimeSettings& settings) {
  Applied applied;
  std::thread([&] {  // its own thread: the test process keeps its scheduling
    applied.warnings = process::applyRealtime(settings);
    applied.policy = sched_getscheduler(0);
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0) {
      applied.cpu_count = CPU_COUNT(&set);
      applied.on_cpu0 = CPU_ISSET(0, &set);
    }
    const sched_param normal{};
    (void)sched_setscheduler(0, SCHED_OTHER, &normal);
  })
      .join();
  return applied;
}

TEST(RealtimeSettings, DefaultsChangeNothing) {
  const Applied applied = applyInThread(config::RealtimeSettings{});
  EXPECT_TRUE(applied.warnings.empty());
  EXPECT_EQ(applied.policy, SCHED_OTHER);
}

TEST(RealtimeSettings, AppliedOrReportedNeverSilentlyDropped) {
  config::RealtimeSettings settings;
  settings.priority = 5;
  settings.cpus = {0};
  const Applied applied = applyInThread(settings);
  auto warned = [&](const std::string& what) {
    for (const std::string& w : applied.warnings) {
      if (w.find(what) != std::string::npos) return true;
    }
    return false;
  };
  // Root (as the tests run here) may; an unprivileged user gets the warning instead.
  EXPECT_TRUE(applied.policy == SCHED_FIFO || warned("SCHED_FIFO")) << applied.policy;
  EXPECT_TRUE((applied.cpu_count == 1 && applied.on_cpu0) || warned("realtime.cpus")) << applied.cpu_count;

  config::RealtimeSettings missing_cpu;
  missing_cpu.cpus = {1023};  // no such CPU here: the affinity call fails, the process goes on
  const Applied none = applyInThread(missing_cpu);
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_NE(none.warnings[0].find("realtime.cpus [1023] not applied"), std::string::npos) << none.warnings[0];
  EXPECT_GE(none.cpu_count, 1);
}

}  // namespace
}  // namespace teleop
