#pragma once
// Registration of the kinematics benchmark cases. Every case is registered as a pair
// "<case>/project" and "<case>/kdl" (either may be missing where a library has no counterpart);
// bench/summarize.py pairs them by that name. Each function reads its inputs from BenchRobot
// objects that must outlive the benchmark run.

#include <string>
#include <vector>

#include "bench_data.hpp"
#include "teleop/config/deployment_config.hpp"

namespace teleop::bench {

/// "<robot>/fk" (forwardKinematics vs ChainFkSolverPos_recursive) and "<robot>/jacobian"
/// (registerJacobianPair).
void registerFkJacobianBenchmarks(const BenchRobot& robot);
/// "<case_name>/project" (forwardKinematics + jacobianBase) and "<case_name>/kdl"
/// (ChainJntToJacSolver::JntToJac, which does its own forward pass).
void registerJacobianPair(const std::string& case_name, const BenchRobot& robot);

/// Titan: "titan/ik_step_{pinv,dls,adaptive}" (SlaveIk with max_iterations = 1 vs one KDL
/// Newton step with ChainIkSolverVel_pinv / _wdls) and "titan/ik_position_*" (SlaveIk to
/// tolerance vs ChainIkSolverPos_NR / _LMA). WAM: "wam/ik_step_{transpose,dls}" (one MasterIk
/// sub-step vs one KDL step) and KDL-only "wam/ik_position_{nr,lma}".
void registerIkBenchmarks(const BenchRobot& titan, const BenchRobot& wam);

/// "cycle/*": master FK + CartesianMapper::update + SlaveIk::solve along a 5 cm/s line, and
/// "wam/master_ik_step": one MasterIk::step() per call along a 5 cm/s line.
void registerCycleBenchmarks(const BenchRobot& titan, const BenchRobot& wam,
                             const config::DeploymentConfig& deployment);

/// Position-IK cases shared with the growth set: SlaveIk dls (lambda 0.05 m) and KDL's
/// ChainIkSolverPos_LMA, both to the same tolerance, with success-rate counters.
void registerProjectDlsSolve(const std::string& name, const BenchRobot& robot, const std::string& label);
void registerKdlLma(const std::string& name, const BenchRobot& robot, const std::string& label);
/// "<case_name>/project" (SlaveIk dls lambda 0.05 m, max_iterations 1) and "<case_name>/kdl" (FK +
/// ChainIkSolverVel_wdls + FK, KDL's one damped solver).
void registerDlsStepPair(const std::string& case_name, const BenchRobot& robot);

/// "growth/nXX/fk_jacobian", "growth/nXX/ik_step_dls" and "growth/nXX/ik_dls" for generic chains
/// of 6..12 joints.
void registerGrowthBenchmarks(const std::vector<const BenchRobot*>& chains);

}  // namespace teleop::bench
