// FK and Jacobian: the project's free functions vs KDL's recursive solvers on the same chain and
// the same random configurations.

#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "benchmarks.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace teleop::bench {

void registerJacobianPair(const std::string& case_name, const BenchRobot& robot) {
  benchmark::RegisterBenchmark((case_name + "/project").c_str(), [&robot](benchmark::State& state) {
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
  benchmark::RegisterBenchmark((case_name + "/kdl").c_str(), [&robot](benchmark::State& state) {
    KDL::ChainJntToJacSolver solver(robot.chain);
    KDL::Jacobian jacobian(robot.chain.getNrOfJoints());
    size_t i = 0;
    for (auto _ : state) {
      solver.JntToJac(robot.configs_kdl[i], jacobian);
      benchmark::DoNotOptimize(jacobian.data.data());
      benchmark::ClobberMemory();
      i = (i + 1) % robot.configs.size();
    }
    state.SetLabel("ChainJntToJacSolver::JntToJac (includes its own forward pass)");
  });
}

void registerFkJacobianBenchmarks(const BenchRobot& robot) {
  const std::string prefix = robot.name + "/";
  benchmark::RegisterBenchmark((prefix + "fk/project").c_str(), [&robot](benchmark::State& state) {
    kin::ChainData data(robot.model);
    size_t i = 0;
    for (auto _ : state) {
      kin::forwardKinematics(robot.model, robot.configs[i], data);
      benchmark::DoNotOptimize(data);
      benchmark::ClobberMemory();
      i = (i + 1) % robot.configs.size();
    }
    state.SetLabel("forwardKinematics: every frame's base pose");
  });
  benchmark::RegisterBenchmark((prefix + "fk/kdl").c_str(), [&robot](benchmark::State& state) {
    KDL::ChainFkSolverPos_recursive fk(robot.chain);
    KDL::Frame base_T_ee;
    size_t i = 0;
    for (auto _ : state) {
      fk.JntToCart(robot.configs_kdl[i], base_T_ee);
      benchmark::DoNotOptimize(base_T_ee);
      benchmark::ClobberMemory();
      i = (i + 1) % robot.configs.size();
    }
    state.SetLabel("ChainFkSolverPos_recursive::JntToCart: EE pose");
  });
  registerJacobianPair(prefix + "jacobian", robot);
}

}  // namespace teleop::bench
