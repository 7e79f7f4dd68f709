// Kinematics benchmarks of the project against Orocos KDL (bench/README.md).
// Set-up first checks that both libraries compute the same FK and Jacobians on every benchmark
// configuration (to kAgreementTolerance); if not, nothing is timed and the program exits 1.
// --check_only runs that check alone (used by ctest: no timing is asserted anywhere).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <optional>
#include <vector>

#include "bench_data.hpp"
#include "benchmarks.hpp"
#include "teleop/config/deployment_config.hpp"

namespace {

/// Fixed random seeds: the same inputs on every run and for both libraries.
constexpr std::uint32_t kTitanSeed = 1;
constexpr std::uint32_t kWamSeed = 2;
constexpr std::uint32_t kGenericSeedBase = 100;
constexpr int kGrowthMinJoints = 6;
constexpr int kGrowthMaxJoints = 12;

}  // namespace

int main(int argc, char** argv) {
  using namespace teleop::bench;
  bool check_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--check_only") == 0) {
      check_only = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  int bench_argc = static_cast<int>(args.size());

  std::deque<BenchRobot> robots;  // stable addresses for the registered lambdas
  std::vector<const BenchRobot*> growth;
  std::optional<teleop::config::DeploymentConfig> deployment;
  try {
    robots.push_back(loadBenchRobot(sourcePath("config/robots/titan.yaml"), kTitanSeed));
    robots.push_back(loadBenchRobot(sourcePath("config/robots/wam.yaml"), kWamSeed));
    for (int n = kGrowthMinJoints; n <= kGrowthMaxJoints; ++n) {
      robots.push_back(makeGenericChain(n, kGenericSeedBase + static_cast<std::uint32_t>(n)));
      growth.push_back(&robots.back());
    }
    deployment.emplace(teleop::config::loadDeployment(sourcePath("config/deployments/local.yaml")));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "kinematics_bench: set-up failed: %s\n", error.what());
    return 1;
  }

  bool all_agree = true;
  for (const BenchRobot& robot : robots) {
    const Agreement agreement = checkAgreement(robot);
    std::fprintf(stderr,
                 "agreement %-10s FK max |diff| %.3g, Jacobian max |diff| %.3g over %zu configs: %s\n",
                 robot.name.c_str(), agreement.fk_max_error, agreement.jacobian_max_error,
                 robot.configs.size(), agreement.ok() ? "ok" : "MISMATCH");
    all_agree = all_agree && agreement.ok();
  }
  if (!all_agree) {
    std::fprintf(stderr,
                 "kinematics_bench: the project's and KDL's FK/Jacobian differ by more than %.0e; the two "
                 "sides would not compute the same thing, so nothing is benchmarked.\n",
                 kAgreementTolerance);
    return 1;
  }
  if (check_only) return 0;

  benchmark::Initialize(&bench_argc, args.data());
  if (benchmark::ReportUnrecognizedArguments(bench_argc, args.data())) return 1;
  try {
    registerFkJacobianBenchmarks(robots[0]);
    registerFkJacobianBenchmarks(robots[1]);
    registerIkBenchmarks(robots[0], robots[1]);
    registerCycleBenchmarks(robots[0], robots[1], *deployment);
    registerGrowthBenchmarks(growth);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "kinematics_bench: registering the benchmarks failed: %s\n", error.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
