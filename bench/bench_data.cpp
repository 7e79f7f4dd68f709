#include "bench_data.hpp"

#include <algorithm>
#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "kdl_chain.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"

#ifndef TELEOP_SOURCE_DIR
#error "TELEOP_SOURCE_DIR must be defined by the build"
#endif

namespace teleop::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

kin::JointVector randomConfig(const kin::ChainModel& model, std::mt19937& rng) {
  kin::JointVector q(model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) {
    std::uniform_real_distribution<double> dist(model.limits(j).position_min, model.limits(j).position_max);
    q[j] = dist(rng);
  }
  return q;
}

void fillInputs(BenchRobot& robot, std::uint32_t seed) {
  std::mt19937 rng(seed);
  robot.chain = toKdlChain(robot.model);
  for (int i = 0; i < kConfigCount; ++i) {
    robot.configs.push_back(randomConfig(robot.model, rng));
    robot.configs_kdl.push_back(toKdl(robot.configs.back()));
  }
  kin::ChainData data(robot.model);
  std::uniform_real_distribution<double> perturbation(-kSeedPerturbationRad, kSeedPerturbationRad);
  const kin::JointVector q_min = robot.model.positionMin(), q_max = robot.model.positionMax();
  for (int i = 0; i < kIkProblemCount; ++i) {
    IkProblem problem;
    problem.q_target = randomConfig(robot.model, rng);
    kin::forwardKinematics(robot.model, problem.q_target, data);
    problem.base_T_target = data.base_T_ee();
    problem.base_T_target_kdl = toKdl(problem.base_T_target);
    problem.seed = problem.q_target;
    for (int j = 0; j < robot.model.jointCount(); ++j) problem.seed[j] += perturbation(rng);
    problem.seed = problem.seed.cwiseMax(q_min).cwiseMin(q_max);
    problem.seed_kdl = toKdl(problem.seed);
    robot.problems.push_back(problem);
  }
}

}  // namespace

std::string sourcePath(const std::string& relative) {
  return std::string(TELEOP_SOURCE_DIR) + "/" + relative;
}

BenchRobot loadBenchRobot(const std::string& path, std::uint32_t seed) {
  config::RobotConfig config = config::loadRobotConfig(path);
  BenchRobot robot{config.model.name(), config.model, config.initial_q, {}, {}, {}, {}};
  fillInputs(robot, seed);
  return robot;
}

BenchRobot makeGenericChain(int joint_count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> a_dist(0.2, 0.4), d_dist(0.0, 0.1), offset_dist(-0.5, 0.5);
  std::vector<kin::DhRow> rows;
  std::vector<kin::JointLimits> limits;
  for (int j = 0; j < joint_count; ++j) {
    kin::DhRow row;
    row.frame = std::to_string(j + 1);
    row.a = a_dist(rng);
    row.alpha = (j % 2 == 0) ? kPi / 2 : -kPi / 2;
    row.d = d_dist(rng);
    row.theta_offset = offset_dist(rng);
    row.joint = j;
    rows.push_back(row);
    limits.push_back(kin::JointLimits{-kPi, kPi, 1.0});
  }
  kin::ChainModel model("generic" + std::to_string(joint_count), rows, limits);
  BenchRobot robot{model.name(), model, kin::JointVector::Zero(joint_count), {}, {}, {}, {}};
  fillInputs(robot, seed + 1);
  return robot;
}

Agreement checkAgreement(const BenchRobot& robot) {
  Agreement agreement;
  kin::ChainData data(robot.model);
  kin::Jacobian jacobian;
  KDL::ChainFkSolverPos_recursive fk(robot.chain);
  KDL::ChainJntToJacSolver jac_solver(robot.chain);
  KDL::Frame base_T_ee;
  KDL::Jacobian jacobian_kdl(robot.chain.getNrOfJoints());
  for (size_t i = 0; i < robot.configs.size(); ++i) {
    kin::forwardKinematics(robot.model, robot.configs[i], data);
    kin::jacobianBase(robot.model, data, jacobian);
    if (fk.JntToCart(robot.configs_kdl[i], base_T_ee) < 0 ||
        jac_solver.JntToJac(robot.configs_kdl[i], jacobian_kdl) < 0) {
      agreement.fk_max_error = agreement.jacobian_max_error = INFINITY;
      return agreement;
    }
    const Eigen::Matrix4d difference = data.base_T_ee().matrix() - fromKdl(base_T_ee).matrix();
    agreement.fk_max_error = std::max(agreement.fk_max_error, difference.cwiseAbs().maxCoeff());
    agreement.jacobian_max_error =
        std::max(agreement.jacobian_max_error, (jacobian - jacobian_kdl.data).cwiseAbs().maxCoeff());
  }
  return agreement;
}

double weightedResidual(const BenchRobot& robot, kin::ChainData& data, const kin::Transform& base_T_target,
                        const kin::JointVector& q, double orientation_weight) {
  kin::forwardKinematics(robot.model, q, data);
  kin::Twist error = kin::poseError(base_T_target, data.base_T_ee());
  error.tail<3>() *= orientation_weight;
  return error.norm();
}

bool withinLimits(const kin::ChainModel& model, const kin::JointVector& q) {
  constexpr double kSlack = 1e-12;
  for (int j = 0; j < model.jointCount(); ++j) {
    if (q[j] < model.limits(j).position_min - kSlack || q[j] > model.limits(j).position_max + kSlack)
      return false;
  }
  return true;
}

}  // namespace teleop::bench
