// PositionIk (the Levenberg-Marquardt position-solve mode): converges from perturbed seeds on the
// Titan within its limits, and rejects bad input without touching q.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "teleop/config/robot_config.hpp"
#include "teleop/ik/position_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::ik {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;

TEST(PositionIk, ConvergesFromPerturbedSeedsWithinTheLimits) {
  const kin::ChainModel model = config::loadRobotConfig(kSourceDir + "/config/robots/titan.yaml").model;
  PositionIk solver(model, SlaveIkParams{});
  kin::ChainData data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> perturbation(-0.3, 0.3);
  const kin::JointVector q_min = model.positionMin(), q_max = model.positionMax();
  int converged = 0;
  constexpr int kProblems = 100;
  for (int i = 0; i < kProblems; ++i) {
    kin::JointVector q_target(model.jointCount());
    for (int j = 0; j < model.jointCount(); ++j)
      q_target[j] = std::uniform_real_distribution<double>(q_min[j], q_max[j])(rng);
    kin::forwardKinematics(model, q_target, data);
    const kin::Transform target = data.base_T_ee();
    kin::JointVector q = q_target;
    for (int j = 0; j < model.jointCount(); ++j) q[j] += perturbation(rng);
    const SolveResult r = solver.solve(target, q);
    EXPECT_TRUE(((q.array() >= q_min.array()) && (q.array() <= q_max.array())).all());
    if (r.status == SolveStatus::kConverged) {
      ++converged;
      EXPECT_LE(r.residual, SlaveIkParams{}.tolerance);
    }
  }
  EXPECT_GE(converged, kProblems - 2);
}

TEST(PositionIk, RejectsBadInputWithoutTouchingQ) {
  const kin::ChainModel model = config::loadRobotConfig(kSourceDir + "/config/robots/titan.yaml").model;
  PositionIk solver(model, SlaveIkParams{});
  kin::JointVector q = kin::JointVector::Zero(model.jointCount());
  q[2] = std::nan("");
  const SolveResult r = solver.solve(kin::Transform::Identity(), q);
  EXPECT_EQ(r.status, SolveStatus::kNotConverged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_TRUE(std::isnan(q[2]));
  kin::JointVector short_q = kin::JointVector::Zero(3);
  EXPECT_EQ(solver.solve(kin::Transform::Identity(), short_q).iterations, 0);
}

}  // namespace
}  // namespace teleop::ik
