// Inverse kinematics: one velocity-IK step per solver, and full position IK to tolerance, the
// project's solvers vs KDL's on the same targets and seeds (bench_data.hpp).

#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "benchmarks.hpp"
#include "kdl_chain.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/ik/position_ik.hpp"
#include "teleop/ik/slave_ik.hpp"

namespace teleop::bench {
namespace {

/// The project's convergence tolerance |e_w| [m] (SlaveIkParams default) and its orientation
/// weight w [m/rad]; every solver's result is judged by |e_w| <= kTolerance.
const ik::SlaveIkParams kDefaultSlaveParams{};
const double kTolerance = kDefaultSlaveParams.tolerance;
const double kOrientationWeight = kDefaultSlaveParams.orientation_weight;
/// KDL's NR stops when every component of the unweighted twist error is below eps; with
/// eps = tolerance / 2 that implies |e_w| <= sqrt(3 + 3 w^2) / 2 * tolerance < tolerance (w = 0.5).
const double kNrEps = kTolerance / 2.0;
/// Iteration budget of every position solver (SlaveIkParams default).
const int kMaxIterations = kDefaultSlaveParams.max_iterations;
/// Damping [m] of the tracking DLS variant (docs/ik_slave.md: ~0.05 m tracks far better than 3.5).
constexpr double kTrackingDamping = 0.05;

ik::SlaveIkParams slaveParams(ik::SlaveIkMethod method, double damping, int max_iterations) {
  ik::SlaveIkParams params;
  params.method = method;
  if (damping > 0.0) params.damping = damping;  // 0: keep the default (used by dls only)
  params.max_iterations = max_iterations;
  return params;
}

/// Task-space weight diag(1, 1, 1, w, w, w) for KDL's wdls and LMA: the project's weighted task.
Eigen::Matrix<double, 6, 1> taskWeight() {
  Eigen::Matrix<double, 6, 1> weight;
  weight << 1, 1, 1, kOrientationWeight, kOrientationWeight, kOrientationWeight;
  return weight;
}

/// KDL's wdls set up as the project's adaptive rule: task weight diag(1,1,1,w,w,w), damping only
/// when sigma_min < eps, growing to lambda (KDL's wdls is adaptive, not constant, damping).
std::unique_ptr<KDL::ChainIkSolverVel_wdls> makeWdls(const KDL::Chain& chain) {
  auto solver = std::make_unique<KDL::ChainIkSolverVel_wdls>(chain, kDefaultSlaveParams.singular_threshold);
  solver->setLambda(kDefaultSlaveParams.max_damping);
  solver->setWeightTS(taskWeight().asDiagonal().toDenseMatrix());
  return solver;
}

/// One KDL Newton step, the same work as one SlaveIk iteration: FK, pose error, velocity IK
/// (which computes the Jacobian, with its own forward pass), q += dq, FK and error again.
class KdlNewtonStep {
 public:
  KdlNewtonStep(const KDL::Chain& chain, KDL::ChainIkSolverVel& velocity_solver)
      : fk_(chain), velocity_solver_(velocity_solver), dq_(chain.getNrOfJoints()) {}
  double run(const KDL::Frame& base_T_target, KDL::JntArray& q) {
    fk_.JntToCart(q, base_T_ee_);
    error_ = KDL::diff(base_T_ee_, base_T_target);
    velocity_solver_.CartToJnt(q, error_, dq_);
    KDL::Add(q, dq_, q);
    fk_.JntToCart(q, base_T_ee_);
    error_ = KDL::diff(base_T_ee_, base_T_target);
    return error_.vel.Norm();
  }

 private:
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel& velocity_solver_;
  KDL::JntArray dq_;
  KDL::Frame base_T_ee_;
  KDL::Twist error_;
};

/// Success statistics of one solver over all problems of a robot (computed once, untimed).
struct SolveStats {
  double success_rate = 0.0;      ///< fraction with |e_w| <= tolerance at the end
  double mean_iterations = -1.0;  ///< -1 where the solver does not report its iterations
  double in_limits_rate = 0.0;    ///< fraction whose solution is within the position limits
};

void setCounters(benchmark::State& state, const SolveStats& stats) {
  state.counters["success_rate"] = stats.success_rate;
  state.counters["in_limits_rate"] = stats.in_limits_rate;
  if (stats.mean_iterations >= 0.0) state.counters["mean_iterations"] = stats.mean_iterations;
}

/// solve(problem, q_out) -> iterations (or -1); stats judged on q_out with the common criterion.
template <typename Solve>
SolveStats measureStats(const BenchRobot& robot, Solve&& solve) {
  SolveStats stats;
  kin::ChainData data(robot.model);
  double iterations = 0.0;
  bool has_iterations = true;
  for (const IkProblem& problem : robot.problems) {
    kin::JointVector q_out;
    const int used = solve(problem, q_out);
    if (used < 0) has_iterations = false;
    iterations += used;
    if (weightedResidual(robot, data, problem.base_T_target, q_out, kOrientationWeight) <= kTolerance)
      stats.success_rate += 1.0;
    if (withinLimits(robot.model, q_out)) stats.in_limits_rate += 1.0;
  }
  const double n = static_cast<double>(robot.problems.size());
  stats.success_rate /= n;
  stats.in_limits_rate /= n;
  stats.mean_iterations = has_iterations ? iterations / n : -1.0;
  return stats;
}

/// Success, in-limits rate and iterations of one of the project's solvers (SlaveIk, PositionIk)
/// on the robot's problems.
template <class Solver>
SolveStats projectStats(const BenchRobot& robot, const ik::SlaveIkParams& params) {
  Solver solver(robot.model, params);
  return measureStats(robot, [&](const IkProblem& problem, kin::JointVector& q_out) {
    q_out = problem.seed;
    return solver.solve(problem.base_T_target, q_out).iterations;
  });
}

/// One of the project's solvers on the robot's problems in turn, each from its seed.
template <class Solver>
void registerProjectSolver(const std::string& name, const BenchRobot& robot, const ik::SlaveIkParams& params,
                           bool with_stats, const std::string& label) {
  const SolveStats stats = with_stats ? projectStats<Solver>(robot, params) : SolveStats{};
  benchmark::RegisterBenchmark(name.c_str(),
                               [&robot, params, stats, with_stats, label](benchmark::State& state) {
                                 Solver solver(robot.model, params);
                                 kin::JointVector q;
                                 size_t i = 0;
                                 for (auto _ : state) {
                                   const IkProblem& problem = robot.problems[i];
                                   q = problem.seed;
                                   benchmark::DoNotOptimize(solver.solve(problem.base_T_target, q));
                                   benchmark::DoNotOptimize(q);
                                   i = (i + 1) % robot.problems.size();
                                 }
                                 if (with_stats) setCounters(state, stats);
                                 state.SetLabel(label);
                               });
}

void registerSlaveIk(const std::string& name, const BenchRobot& robot, const ik::SlaveIkParams& params,
                     bool with_stats, const std::string& label) {
  registerProjectSolver<ik::SlaveIk>(name, robot, params, with_stats, label);
}

/// PositionIk (Levenberg-Marquardt on the weighted task) to tolerance, with success counters.
void registerPositionIk(const std::string& name, const BenchRobot& robot, const std::string& label) {
  registerProjectSolver<ik::PositionIk>(
      name, robot, slaveParams(ik::SlaveIkMethod::kDampedLeastSquares, kTrackingDamping, kMaxIterations), true, label);
}

enum class KdlVelocity { kPinv, kWdls };

std::unique_ptr<KDL::ChainIkSolverVel> makeVelocitySolver(const KDL::Chain& chain, KdlVelocity kind) {
  if (kind == KdlVelocity::kPinv) return std::make_unique<KDL::ChainIkSolverVel_pinv>(chain);
  return makeWdls(chain);
}

void registerKdlStep(const std::string& name, const BenchRobot& robot, KdlVelocity kind,
                     const std::string& label) {
  benchmark::RegisterBenchmark(name.c_str(), [&robot, kind, label](benchmark::State& state) {
    auto velocity_solver = makeVelocitySolver(robot.chain, kind);
    KdlNewtonStep step(robot.chain, *velocity_solver);
    KDL::JntArray q(robot.chain.getNrOfJoints());
    size_t i = 0;
    for (auto _ : state) {
      const IkProblem& problem = robot.problems[i];
      q = problem.seed_kdl;
      benchmark::DoNotOptimize(step.run(problem.base_T_target_kdl, q));
      benchmark::DoNotOptimize(q.data.data());
      i = (i + 1) % robot.problems.size();
    }
    state.SetLabel(label);
  });
}

/// The timed loop of a KDL position solver: one CartToJnt per iteration, cycling through the
/// robot's problems.
template <class Solver>
void timeKdlSolves(benchmark::State& state, Solver& solver, const BenchRobot& robot, const SolveStats& stats) {
  KDL::JntArray q(robot.chain.getNrOfJoints());
  size_t i = 0;
  for (auto _ : state) {
    const IkProblem& problem = robot.problems[i];
    benchmark::DoNotOptimize(solver.CartToJnt(problem.seed_kdl, problem.base_T_target_kdl, q));
    benchmark::DoNotOptimize(q.data.data());
    i = (i + 1) % robot.problems.size();
  }
  setCounters(state, stats);
}

void registerKdlNr(const std::string& name, const BenchRobot& robot, KdlVelocity kind,
                   const std::string& label) {
  SolveStats stats;
  {
    auto velocity_solver = makeVelocitySolver(robot.chain, kind);
    KDL::ChainFkSolverPos_recursive fk(robot.chain);
    KDL::ChainIkSolverPos_NR solver(robot.chain, fk, *velocity_solver, static_cast<unsigned>(kMaxIterations),
                                    kNrEps);
    KDL::JntArray q_kdl(robot.chain.getNrOfJoints());
    stats = measureStats(robot, [&](const IkProblem& problem, kin::JointVector& q_out) {
      solver.CartToJnt(problem.seed_kdl, problem.base_T_target_kdl, q_kdl);
      q_out = fromKdl(q_kdl);
      return -1;  // ChainIkSolverPos_NR does not report its iteration count
    });
  }
  benchmark::RegisterBenchmark(name.c_str(), [&robot, kind, stats, label](benchmark::State& state) {
    auto velocity_solver = makeVelocitySolver(robot.chain, kind);
    KDL::ChainFkSolverPos_recursive fk(robot.chain);
    KDL::ChainIkSolverPos_NR solver(robot.chain, fk, *velocity_solver, static_cast<unsigned>(kMaxIterations),
                                    kNrEps);
    timeKdlSolves(state, solver, robot, stats);
    state.SetLabel(label);
  });
}

}  // namespace

void registerKdlLma(const std::string& name, const BenchRobot& robot, const std::string& label) {
  SolveStats stats;
  {
    KDL::ChainIkSolverPos_LMA solver(robot.chain, taskWeight(), kTolerance, kMaxIterations);
    KDL::JntArray q_kdl(robot.chain.getNrOfJoints());
    stats = measureStats(robot, [&](const IkProblem& problem, kin::JointVector& q_out) {
      solver.CartToJnt(problem.seed_kdl, problem.base_T_target_kdl, q_kdl);
      q_out = fromKdl(q_kdl);
      return solver.lastNrOfIter;
    });
  }
  benchmark::RegisterBenchmark(name.c_str(), [&robot, stats, label](benchmark::State& state) {
    KDL::ChainIkSolverPos_LMA solver(robot.chain, taskWeight(), kTolerance, kMaxIterations);
    timeKdlSolves(state, solver, robot, stats);
    state.SetLabel(label);
  });
}

void registerProjectDlsSolve(const std::string& name, const BenchRobot& robot, const std::string& label) {
  registerSlaveIk(name, robot,
                  slaveParams(ik::SlaveIkMethod::kDampedLeastSquares, kTrackingDamping, kMaxIterations), true,
                  label);
}

/// A tracking cycle as the slave controller runs it: one SlaveIk solve (max_iterations 1) per
/// target of a smooth path (every joint swings 0.2 rad about the robot's initial configuration,
/// 2000 targets per period: ~0.6 mrad per step, a 1 kHz stream of a 2 s motion), each seeded
/// with the previous solve's result.
void registerSlaveIkTracking(const std::string& name, const BenchRobot& robot, const ik::SlaveIkParams& params,
                             const std::string& label) {
  constexpr int kPathSteps = 2000;
  auto path = std::make_shared<std::vector<kin::Transform>>();
  kin::ChainData data(robot.model);
  for (int k = 0; k < kPathSteps; ++k) {
    kin::JointVector q = robot.initial_q;
    for (int j = 0; j < q.size(); ++j) q[j] += 0.2 * std::sin(2.0 * M_PI * k / kPathSteps + 0.7 * j);
    kin::forwardKinematics(robot.model, q, data);
    path->push_back(data.base_T_ee());
  }
  benchmark::RegisterBenchmark(name.c_str(), [&robot, params, path, label](benchmark::State& state) {
    ik::SlaveIk solver(robot.model, params);
    kin::JointVector q = robot.initial_q;
    for (int j = 0; j < q.size(); ++j) q[j] += 0.2 * std::sin(0.7 * j);
    size_t k = 0;
    double iterations = 0.0;
    for (auto _ : state) {
      const ik::SolveResult result = solver.solve((*path)[k], q);
      iterations += result.iterations;
      benchmark::DoNotOptimize(q);
      k = (k + 1) % path->size();
    }
    // A cycle that needed no step (already within tolerance) would be cheaper: show there were none.
    state.counters["mean_iterations"] = iterations / static_cast<double>(state.iterations());
    state.SetLabel(label);
  });
}

void registerDlsStepPair(const std::string& case_name, const BenchRobot& robot) {
  registerSlaveIk(case_name + "/project", robot,
                  slaveParams(ik::SlaveIkMethod::kDampedLeastSquares, kTrackingDamping, 1), false,
                  "SlaveIk dls, max_iterations 1");
  registerKdlStep(case_name + "/kdl", robot, KdlVelocity::kWdls,
                  "FK + ChainIkSolverVel_wdls (adaptive damping: KDL has no constant-damping solver) + FK");
}

namespace {

/// The label of every LMA case: its task weight L is the project's e_w weighting.
const char* const kLmaLabel = "ChainIkSolverPos_LMA, L = diag(1,1,1,w,w,w)";

/// "<case_name>/project" (SlaveIk pinv to tolerance) and "<case_name>/kdl" (ChainIkSolverPos_NR with
/// ChainIkSolverVel_pinv).
void registerPinvPositionPair(const std::string& case_name, const BenchRobot& robot,
                              const std::string& project_label) {
  registerSlaveIk(case_name + "/project", robot,
                  slaveParams(ik::SlaveIkMethod::kPseudoInverse, 0.0, kMaxIterations), true, project_label);
  registerKdlNr(case_name + "/kdl", robot, KdlVelocity::kPinv, "ChainIkSolverPos_NR + ChainIkSolverVel_pinv");
}

/// "<case_name>/project" (SlaveIk dls lambda 0.05 m to tolerance) and "<case_name>/kdl" (LMA).
void registerDlsPositionPair(const std::string& case_name, const BenchRobot& robot,
                             const std::string& project_label) {
  registerProjectDlsSolve(case_name + "/project", robot, project_label);
  registerKdlLma(case_name + "/kdl", robot, kLmaLabel);
}

/// "<case_name>/project" (PositionIk, Levenberg-Marquardt) and "<case_name>/kdl" (LMA).
void registerLmPositionPair(const std::string& case_name, const BenchRobot& robot,
                            const std::string& project_label) {
  registerPositionIk(case_name + "/project", robot, project_label);
  registerKdlLma(case_name + "/kdl", robot, kLmaLabel);
}

}  // namespace

void registerIkBenchmarks(const BenchRobot& titan, const BenchRobot& wam) {
  using ik::SlaveIkMethod;
  // One velocity-IK step: SlaveIk with max_iterations = 1 (FK, e_w, J_w and its decomposition, rule, step
  // clamp, q += dq, limit clamp, FK, e_w) vs one KDL Newton step (KdlNewtonStep).
  registerSlaveIk("titan/ik_step_pinv/project", titan, slaveParams(SlaveIkMethod::kPseudoInverse, 0.0, 1),
                  false, "SlaveIk pinv, max_iterations 1");
  registerKdlStep("titan/ik_step_pinv/kdl", titan, KdlVelocity::kPinv, "FK + ChainIkSolverVel_pinv + FK");
  registerDlsStepPair("titan/ik_step_dls", titan);
  registerSlaveIkTracking("titan/ik_cycle_dls/project", titan,
                          slaveParams(SlaveIkMethod::kDampedLeastSquares, kTrackingDamping, 1),
                          "SlaveIk dls, max_iterations 1, seeded with the previous cycle's result");
  registerSlaveIk("titan/ik_step_adaptive/project", titan,
                  slaveParams(SlaveIkMethod::kAdaptiveDamping, 0.0, 1), false,
                  "SlaveIk adaptive_dls, max_iterations 1");
  registerKdlStep("titan/ik_step_adaptive/kdl", titan, KdlVelocity::kWdls, "FK + ChainIkSolverVel_wdls + FK");

  // Position IK to tolerance from perturbed seeds.
  registerPinvPositionPair("titan/ik_position_pinv", titan,
                           "SlaveIk pinv to tolerance (cut-off 25, halving, step clamp, joint limits)");
  registerSlaveIk("titan/ik_position_adaptive/project", titan,
                  slaveParams(SlaveIkMethod::kAdaptiveDamping, 0.0, kMaxIterations), true,
                  "SlaveIk adaptive_dls to tolerance");
  registerKdlNr("titan/ik_position_adaptive/kdl", titan, KdlVelocity::kWdls,
                "ChainIkSolverPos_NR + ChainIkSolverVel_wdls (same adaptive-damping rule)");
  registerDlsPositionPair("titan/ik_position_dls", titan, "SlaveIk dls lambda 0.05 m to tolerance");
  // The position-solve mode (not a seed rule, not used by the stations) against the same LMA.
  registerLmPositionPair("titan/ik_position_lm", titan,
                         "PositionIk: Levenberg-Marquardt on e_w, adaptive mu, step clamp, joint limits");
  // The seed's lambda = 3.5 (chapter 6.2). KDL has no constant-damping solver, so this case is
  // project-only.
  registerSlaveIk("titan/ik_position_dls_seed/project", titan,
                  slaveParams(SlaveIkMethod::kDampedLeastSquares, 3.5, kMaxIterations), true,
                  "SlaveIk dls lambda 3.5 (the seed's chapter 6.2) to tolerance");

  // WAM: one MasterIk sub-step (1 ms, constraints as in wam_constraints.yaml) vs one KDL step.
  ik::MasterIkParams master_params =
      config::loadMasterIkParams(sourcePath("config/master/wam_constraints.yaml"));
  master_params.substeps = 1;
  for (const ik::MasterIkLaw law :
       {ik::MasterIkLaw::kJacobianTranspose, ik::MasterIkLaw::kDampedLeastSquares}) {
    ik::MasterIkParams params = master_params;
    params.law = law;
    const std::string law_name = ik::toString(law);
    benchmark::RegisterBenchmark(
        ("wam/ik_step_" + law_name + "/project").c_str(), [&wam, params, law_name](benchmark::State& state) {
          ik::MasterIk solver(wam.model, params);
          constexpr double kSubstepDt = 0.001;  // one 1 ms sub-step
          kin::JointVector q;
          size_t i = 0;
          for (auto _ : state) {
            const IkProblem& problem = wam.problems[i];
            q = problem.seed;
            benchmark::DoNotOptimize(solver.step(problem.base_T_target, kSubstepDt, q));
            benchmark::DoNotOptimize(q);
            i = (i + 1) % wam.problems.size();
          }
          state.SetLabel("MasterIk::step, " + law_name + " law, substeps 1");
        });
  }
  registerKdlStep("wam/ik_step_transpose/kdl", wam, KdlVelocity::kPinv, "FK + ChainIkSolverVel_pinv + FK");
  registerKdlStep("wam/ik_step_dls/kdl", wam, KdlVelocity::kWdls, "FK + ChainIkSolverVel_wdls + FK");
  // WAM position IK as a plain 7-joint chain (no constraints, minimum-norm steps): SlaveIk works
  // on any chain of 6 to 12 joints.
  registerPinvPositionPair("wam/ik_position_pinv", wam, "SlaveIk pinv (7 joints, minimum norm) to tolerance");
  registerDlsPositionPair("wam/ik_position_dls", wam, "SlaveIk dls lambda 0.05 m (7 joints) to tolerance");
  registerLmPositionPair("wam/ik_position_lm", wam, "PositionIk (7 joints, minimum norm) to tolerance");
}

}  // namespace teleop::bench
