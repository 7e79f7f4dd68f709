// A whole mapping cycle per call (master FK -> CartesianMapper::update -> slave IK to tolerance
// from the previous solution) along a 5 cm/s line, and one MasterIk::step() per call along the
// same line. The master's joint trajectory is made once by MasterIk (the sim driver's method).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <memory>

#include "benchmarks.hpp"
#include "kdl_chain.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/mapping/cartesian_mapper.hpp"

namespace teleop::bench {
namespace {

/// The seed's 10 ms time step [s].
constexpr double kCycleDt = 0.01;
/// Master EE speed along the line [m/s] (the chapter 6 trajectories run at 4-5 cm/s).
constexpr double kLineSpeed = 0.05;
/// Cycles of one leg of the line: 2 s, 10 cm. The line is run forward then back (ping-pong), so
/// the benchmark can loop over it for ever without a jump.
constexpr int kLegCycles = 200;

const ik::SlaveIkParams kDefaultSlaveParams{};

/// Master joints along the line, in both libraries' types, and the desired master EE poses.
struct MasterLine {
  std::vector<kin::JointVector> q;
  std::vector<KDL::JntArray> q_kdl;
  std::vector<kin::Transform> base_T_desired;
  std::vector<KDL::Frame> base_T_desired_kdl;
};

MasterLine makeMasterLine(const BenchRobot& wam, const ik::MasterIkParams& params) {
  ik::MasterIk solver(wam.model, params);
  kin::ChainData data(wam.model);
  kin::JointVector q = wam.initial_q;
  solver.reset(q);
  kin::forwardKinematics(wam.model, q, data);
  const kin::Transform base_T_start = data.base_T_ee();
  std::vector<kin::JointVector> leg_q;
  std::vector<kin::Transform> leg_desired;
  for (int k = 0; k <= kLegCycles; ++k) {
    kin::Transform desired = base_T_start;
    desired.translation().y() += kLineSpeed * kCycleDt * k;  // +Y of the WAM base frame
    if (k > 0) solver.step(desired, kCycleDt, q);
    leg_q.push_back(q);
    leg_desired.push_back(desired);
  }
  MasterLine line;
  for (int k = 0; k <= kLegCycles; ++k) {
    line.q.push_back(leg_q[static_cast<size_t>(k)]);
    line.base_T_desired.push_back(leg_desired[static_cast<size_t>(k)]);
  }
  for (int k = kLegCycles - 1; k > 0; --k) {
    line.q.push_back(leg_q[static_cast<size_t>(k)]);
    line.base_T_desired.push_back(leg_desired[static_cast<size_t>(k)]);
  }
  for (size_t k = 0; k < line.q.size(); ++k) {
    line.q_kdl.push_back(toKdl(line.q[k]));
    line.base_T_desired_kdl.push_back(toKdl(line.base_T_desired[k]));
  }
  return line;
}

/// Outcome of one slave solve within a cycle.
struct CycleOutcome {
  bool converged = false;
  int iterations = -1;  ///< -1 where the solver does not report it
};

/// The project's cycle: kin::forwardKinematics (WAM) -> CartesianMapper::update -> SlaveIk::solve
/// from the previous slave solution.
class ProjectCycle {
 public:
  ProjectCycle(const BenchRobot& titan, const BenchRobot& wam, const MasterLine& line,
               const mapping::MappingParams& mapping_params, const ik::SlaveIkParams& slave_params)
      : wam_(wam),
        line_(line),
        master_data_(wam.model),
        mapper_(mapping_params),
        slave_(titan.model, slave_params),
        q_slave_(titan.initial_q) {
    kin::ChainData slave_data(titan.model);
    kin::forwardKinematics(titan.model, q_slave_, slave_data);
    kin::forwardKinematics(wam.model, line.q[0], master_data_);
    mapper_.engage(master_data_.base_T_ee(), slave_data.base_T_ee(), time_, output_);
  }
  CycleOutcome run() {
    index_ = (index_ + 1) % line_.q.size();
    time_ += kCycleDt;
    kin::forwardKinematics(wam_.model, line_.q[index_], master_data_);
    mapper_.update(master_data_.base_T_ee(), time_, output_);
    const ik::SolveResult result = slave_.solve(output_.slave_base_T_target, q_slave_);
    return {result.status == ik::SolveStatus::kConverged, result.iterations};
  }

 private:
  const BenchRobot& wam_;
  const MasterLine& line_;
  kin::ChainData master_data_;
  mapping::CartesianMapper mapper_;
  ik::SlaveIk slave_;
  kin::JointVector q_slave_;
  mapping::MappingOutput output_;
  size_t index_ = 0;
  double time_ = 0.0;
};

enum class KdlSlaveSolver { kLma, kNrPinv, kNrWdls };

/// The same cycle with KDL for both kinematics: ChainFkSolverPos_recursive (WAM) -> the same
/// CartesianMapper -> a KDL position solver from the previous slave solution (to the same
/// tolerance). Frames are converted to and from Eigen for the mapper (counted).
class KdlCycle {
 public:
  KdlCycle(const BenchRobot& titan, const BenchRobot& wam, const MasterLine& line,
           const mapping::MappingParams& mapping_params, KdlSlaveSolver kind)
      : line_(line),
        master_fk_(wam.chain),
        slave_fk_(titan.chain),
        mapper_(mapping_params),
        q_slave_(toKdl(titan.initial_q)),
        q_out_(titan.chain.getNrOfJoints()) {
    const ik::SlaveIkParams& defaults = kDefaultSlaveParams;
    const double w = defaults.orientation_weight;
    Eigen::Matrix<double, 6, 1> weight;
    weight << 1, 1, 1, w, w, w;
    if (kind == KdlSlaveSolver::kLma) {
      lma_ = std::make_unique<KDL::ChainIkSolverPos_LMA>(titan.chain, weight, defaults.tolerance,
                                                         defaults.max_iterations);
    } else {
      if (kind == KdlSlaveSolver::kNrPinv) {
        velocity_ = std::make_unique<KDL::ChainIkSolverVel_pinv>(titan.chain);
      } else {
        auto wdls = std::make_unique<KDL::ChainIkSolverVel_wdls>(titan.chain, defaults.singular_threshold);
        wdls->setLambda(defaults.max_damping);
        wdls->setWeightTS(weight.asDiagonal().toDenseMatrix());
        velocity_ = std::move(wdls);
      }
      // NR's per-component stop at tolerance / 2 implies |e_w| <= tolerance (see ik_bench.cpp).
      nr_ = std::make_unique<KDL::ChainIkSolverPos_NR>(titan.chain, slave_fk_, *velocity_,
                                                       static_cast<unsigned>(defaults.max_iterations),
                                                       defaults.tolerance / 2.0);
    }
    KDL::Frame master_pose, slave_pose;
    master_fk_.JntToCart(line.q_kdl[0], master_pose);
    slave_fk_.JntToCart(q_slave_, slave_pose);
    mapper_.engage(fromKdl(master_pose), fromKdl(slave_pose), time_, output_);
  }
  CycleOutcome run() {
    index_ = (index_ + 1) % line_.q.size();
    time_ += kCycleDt;
    master_fk_.JntToCart(line_.q_kdl[index_], master_pose_);
    mapper_.update(fromKdl(master_pose_), time_, output_);
    const KDL::Frame target = toKdl(output_.slave_base_T_target);
    CycleOutcome outcome;
    if (lma_) {
      outcome.converged = lma_->CartToJnt(q_slave_, target, q_out_) == KDL::SolverI::E_NOERROR;
      outcome.iterations = lma_->lastNrOfIter;
    } else {
      outcome.converged = nr_->CartToJnt(q_slave_, target, q_out_) >= KDL::SolverI::E_NOERROR;
    }
    q_slave_ = q_out_;
    return outcome;
  }

 private:
  const MasterLine& line_;
  KDL::ChainFkSolverPos_recursive master_fk_, slave_fk_;
  mapping::CartesianMapper mapper_;
  std::unique_ptr<KDL::ChainIkSolverVel> velocity_;
  std::unique_ptr<KDL::ChainIkSolverPos_NR> nr_;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma_;
  KDL::JntArray q_slave_, q_out_;
  KDL::Frame master_pose_;
  mapping::MappingOutput output_;
  size_t index_ = 0;
  double time_ = 0.0;
};

/// Runs two ping-pong periods and returns the converged fraction and mean iterations of the second.
template <typename Cycle>
void setCycleCounters(benchmark::State& state, Cycle& cycle, size_t period) {
  for (size_t k = 0; k < period; ++k) cycle.run();
  double converged = 0.0, iterations = 0.0;
  bool has_iterations = true;
  for (size_t k = 0; k < period; ++k) {
    const CycleOutcome outcome = cycle.run();
    converged += outcome.converged ? 1.0 : 0.0;
    if (outcome.iterations < 0) has_iterations = false;
    iterations += outcome.iterations;
  }
  state.counters["success_rate"] = converged / static_cast<double>(period);
  if (has_iterations) state.counters["mean_iterations"] = iterations / static_cast<double>(period);
}

}  // namespace

void registerCycleBenchmarks(const BenchRobot& titan, const BenchRobot& wam,
                             const config::DeploymentConfig& deployment) {
  const ik::MasterIkParams master_params =
      config::loadMasterIkParams(sourcePath("config/master/wam_constraints.yaml"));
  // Shared by every registered lambda; lives until the process ends.
  static const MasterLine line = makeMasterLine(wam, master_params);
  const mapping::MappingParams mapping_params = deployment.mapper.mapping;

  struct Variant {
    std::string name;
    ik::SlaveIkParams project;
    KdlSlaveSolver kdl;
    std::string project_label;
    std::string kdl_label;
  };
  ik::SlaveIkParams dls = kDefaultSlaveParams, dls_seed = kDefaultSlaveParams, adaptive = kDefaultSlaveParams,
                    pinv = kDefaultSlaveParams;
  dls.method = dls_seed.method = ik::SlaveIkMethod::kDampedLeastSquares;
  dls.damping = 0.05;
  dls_seed.damping = 3.5;  // chapter 6.2 (the titan_dls_* scenarios)
  char deployment_label[96];
  std::snprintf(deployment_label, sizeof deployment_label, "%s lambda %g, %d iterations (local.yaml)",
                ik::toString(deployment.slave.ik.method), deployment.slave.ik.damping,
                deployment.slave.ik.max_iterations);
  adaptive.method = ik::SlaveIkMethod::kAdaptiveDamping;
  pinv.method = ik::SlaveIkMethod::kPseudoInverse;
  const std::vector<Variant> variants = {
      {"cycle/dls_deployment", deployment.slave.ik, KdlSlaveSolver::kLma, deployment_label, "LMA"},
      {"cycle/dls_seed", dls_seed, KdlSlaveSolver::kLma, "dls lambda 3.5 (the seed's chapter 6.2)", "LMA"},
      {"cycle/dls", dls, KdlSlaveSolver::kLma, "dls lambda 0.05", "LMA"},
      {"cycle/adaptive", adaptive, KdlSlaveSolver::kNrWdls, "adaptive_dls", "NR + wdls"},
      {"cycle/pinv", pinv, KdlSlaveSolver::kNrPinv, "pinv", "NR + pinv"},
  };
  for (const Variant& variant : variants) {
    benchmark::RegisterBenchmark((variant.name + "/project").c_str(), [&titan, &wam, mapping_params,
                                                                       variant](benchmark::State& state) {
      ProjectCycle cycle(titan, wam, line, mapping_params, variant.project);
      for (auto _ : state) benchmark::DoNotOptimize(cycle.run());
      ProjectCycle stats_cycle(titan, wam, line, mapping_params, variant.project);
      setCycleCounters(state, stats_cycle, line.q.size());
      state.SetLabel("FK + CartesianMapper::update + SlaveIk " + variant.project_label);
    });
    benchmark::RegisterBenchmark(
        (variant.name + "/kdl").c_str(), [&titan, &wam, mapping_params, variant](benchmark::State& state) {
          KdlCycle cycle(titan, wam, line, mapping_params, variant.kdl);
          for (auto _ : state) benchmark::DoNotOptimize(cycle.run());
          KdlCycle stats_cycle(titan, wam, line, mapping_params, variant.kdl);
          setCycleCounters(state, stats_cycle, line.q.size());
          state.SetLabel("KDL FK + CartesianMapper::update + KDL " + variant.kdl_label);
        });
  }

  // One MasterIk::step() (10 sub-steps of 1 ms, wam_constraints.yaml) per call tracking the line,
  // vs KDL's LMA solved to tolerance from the previous solution to the same desired pose: the
  // per-cycle work of each; MasterIk is a tracker (it does not iterate to a tolerance).
  benchmark::RegisterBenchmark("wam/master_ik_step/project", [&wam, master_params](benchmark::State& state) {
    ik::MasterIk solver(wam.model, master_params);
    kin::JointVector q = line.q[0];
    solver.reset(q);
    size_t k = 0;
    for (auto _ : state) {
      k = (k + 1) % line.q.size();
      benchmark::DoNotOptimize(solver.step(line.base_T_desired[k], kCycleDt, q));
    }
    // Tracking quality over one period, from a fresh start.
    ik::MasterIk stats_solver(wam.model, master_params);
    q = line.q[0];
    stats_solver.reset(q);
    double converged = 0.0, max_position_error = 0.0;
    for (size_t j = 1; j <= line.q.size(); ++j) {
      const ik::MasterIkResult result =
          stats_solver.step(line.base_T_desired[j % line.q.size()], kCycleDt, q);
      converged += result.solve.status == ik::SolveStatus::kConverged ? 1.0 : 0.0;
      max_position_error = std::max(max_position_error, result.position_error);
    }
    state.counters["success_rate"] = converged / static_cast<double>(line.q.size());
    state.counters["max_position_error_m"] = max_position_error;
    state.SetLabel("MasterIk::step (transpose law, 10 sub-steps): a tracker, not a position solver");
  });
  benchmark::RegisterBenchmark("wam/master_ik_step/kdl", [&wam](benchmark::State& state) {
    const double w = kDefaultSlaveParams.orientation_weight;
    Eigen::Matrix<double, 6, 1> weight;
    weight << 1, 1, 1, w, w, w;
    KDL::ChainIkSolverPos_LMA solver(wam.chain, weight, kDefaultSlaveParams.tolerance,
                                     kDefaultSlaveParams.max_iterations);
    KDL::JntArray q = line.q_kdl[0], q_out(wam.chain.getNrOfJoints());
    size_t k = 0;
    for (auto _ : state) {
      k = (k + 1) % line.q.size();
      benchmark::DoNotOptimize(solver.CartToJnt(q, line.base_T_desired_kdl[k], q_out));
      q = q_out;
    }
    q = line.q_kdl[0];
    double converged = 0.0;
    for (size_t j = 1; j <= line.q.size(); ++j) {
      converged +=
          solver.CartToJnt(q, line.base_T_desired_kdl[j % line.q.size()], q_out) == KDL::SolverI::E_NOERROR;
      q = q_out;
    }
    state.counters["success_rate"] = converged / static_cast<double>(line.q.size());
    state.SetLabel("ChainIkSolverPos_LMA to tolerance from the previous solution");
  });
}

}  // namespace teleop::bench
