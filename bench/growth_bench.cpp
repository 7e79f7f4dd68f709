// Growth with chain length: FK + Jacobian, and one position-IK solve to tolerance, on generic
// chains of 6..12 joints (bench_data.hpp makeGenericChain). The project's SlaveIk is 6-joint only
// (square Jacobian), so "growth/nXX/ik_dls/project" exists for n = 6 alone: an N-joint DLS
// solver would be needed in common/ik for the project's side of the curve.

#include <benchmark/benchmark.h>

#include <cstdio>

#include <kdl/chainjnttojacsolver.hpp>

#include "benchmarks.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace teleop::bench {

void registerGrowthBenchmarks(const std::vector<const BenchRobot*>& chains) {
  for (const BenchRobot* chain : chains) {
    const BenchRobot& robot = *chain;
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "growth/n%02d/", robot.model.jointCount());
    benchmark::RegisterBenchmark((std::string(prefix) + "fk_jacobian/project").c_str(),
                                 [&robot](benchmark::State& state) {
                                   kin::ChainData data(robot.model);
                                   kin::Jacobian jacobian(6, robot.model.jointCount());
                                   size_t i = 0;
                                   for (auto _ : state) {
                                     kin::forwardKinematics(robot.model, robot.configs[i], data);
                                     kin::jacobianBase(robot.model, data, jacobian);
                                     benchmark::DoNotOptimize(jacobian);
                                     benchmark::ClobberMemory();
                                     i = (i + 1) % robot.configs.size();
                                   }
                                   state.SetLabel("forwardKinematics + jacobianBase");
                                 });
    benchmark::RegisterBenchmark((std::string(prefix) + "fk_jacobian/kdl").c_str(), [&robot](benchmark::State& state) {
      KDL::ChainJntToJacSolver solver(robot.chain);
      KDL::Jacobian jacobian(robot.chain.getNrOfJoints());
      size_t i = 0;
      for (auto _ : state) {
        solver.JntToJac(robot.configs_kdl[i], jacobian);
        benchmark::DoNotOptimize(jacobian.data.data());
        benchmark::ClobberMemory();
        i = (i + 1) % robot.configs.size();
      }
      state.SetLabel("ChainJntToJacSolver::JntToJac");
    });
    if (robot.model.jointCount() == 6)
      registerProjectDlsSolve(std::string(prefix) + "ik_dls/project", robot, "SlaveIk dls lambda 0.05 m to tolerance");
    registerKdlLma(std::string(prefix) + "ik_dls/kdl", robot, "ChainIkSolverPos_LMA, L = diag(1,1,1,w,w,w)");
  }
}

}  // namespace teleop::bench
