// Growth with chain length on generic chains of 6..12 joints (bench_data.hpp makeGenericChain):
// FK + Jacobian, one DLS step, and one position-IK solve to tolerance, each against KDL.

#include <cstdio>
#include <string>

#include "benchmarks.hpp"

namespace teleop::bench {

void registerGrowthBenchmarks(const std::vector<const BenchRobot*>& chains) {
  for (const BenchRobot* chain : chains) {
    const BenchRobot& robot = *chain;
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "growth/n%02d/", robot.model.jointCount());
    registerJacobianPair(std::string(prefix) + "fk_jacobian", robot);
    registerDlsStepPair(std::string(prefix) + "ik_step_dls", robot);
    registerProjectDlsSolve(std::string(prefix) + "ik_dls/project", robot,
                            "SlaveIk dls lambda 0.05 m to tolerance");
    registerKdlLma(std::string(prefix) + "ik_dls/kdl", robot, "ChainIkSolverPos_LMA, L = diag(1,1,1,w,w,w)");
  }
}

}  // namespace teleop::bench
