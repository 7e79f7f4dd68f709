// SlaveIk on chains other than the Titan: 6 to kin::kMaxJoints joints (minimum-norm steps on a
// redundant chain), and rejection of chains too short for a 6-D pose.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"

namespace teleop::ik {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// A spatial chain of revolute joints with alternating +-90 deg twists and uneven links, so that
/// no two axes stay parallel (a 6-joint one is a general, non-spherical-wrist arm).
kin::ChainModel chainOf(int joint_count) {
  std::vector<kin::DhRow> rows;
  std::vector<kin::JointLimits> limits;
  for (int j = 0; j < joint_count; ++j) {
    const double a = 0.25 + 0.03 * (j % 3), d = 0.02 * (j % 2), offset = 0.1 * (j % 4) - 0.15;
    rows.push_back({"f" + std::to_string(j + 1), a, (j % 2 == 0) ? M_PI / 2 : -M_PI / 2, d, offset, j});
    limits.push_back({-3.0, 3.0, 1.0});
  }
  return kin::ChainModel("chain" + std::to_string(joint_count), rows, limits);
}

kin::Transform eePose(const kin::ChainModel& model, const kin::JointVector& q) {
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  return data.base_T_ee();
}

kin::JointVector randomConfiguration(int joint_count, std::mt19937& rng) {
  kin::JointVector q(joint_count);
  for (int k = 0; k < joint_count; ++k) q[k] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
  return q;
}

/// Condition number of the weighted Jacobian at q.
double conditionNumber(const kin::ChainModel& model, const kin::JointVector& q) {
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  kin::Jacobian jacobian;
  kin::jacobianBase(model, data, jacobian);
  Vector6d weight;
  weight << 1, 1, 1, SlaveIkParams{}.orientation_weight, SlaveIkParams{}.orientation_weight,
      SlaveIkParams{}.orientation_weight;
  const Eigen::MatrixXd j = weight.asDiagonal() * jacobian;
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues();
  return sigma(0) / sigma(5);
}

SlaveIkParams paramsFor(SlaveIkMethod method) {
  SlaveIkParams p;
  p.method = method;
  p.damping = 0.05;
  p.max_iterations = method == SlaveIkMethod::kJacobianTranspose ? 5000 : 200;
  return p;
}

TEST(SlaveIkChainLength, RejectsAChainOfFewerThanSixJoints) {
  EXPECT_THROW(SlaveIk(chainOf(5), SlaveIkParams{}), std::invalid_argument);
  EXPECT_NO_THROW(SlaveIk(chainOf(6), SlaveIkParams{}));
  EXPECT_NO_THROW(SlaveIk(chainOf(kin::kMaxJoints), SlaveIkParams{}));
}

TEST(SlaveIkChainLength, RejectsAJointVectorOfTheWrongSize) {
  SlaveIk solver(chainOf(9), paramsFor(SlaveIkMethod::kDampedLeastSquares));
  kin::JointVector q = kin::JointVector::Zero(8);
  const SolveResult r = solver.solve(eePose(chainOf(9), kin::JointVector::Zero(9)), q);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.status, SolveStatus::kNotConverged);
  EXPECT_EQ(q, kin::JointVector::Zero(8));
}

// Every rule reaches a nearby reachable, well-conditioned pose on every chain length, to the tolerance, with
// q inside the limits: the solver handles 6xN Jacobians for N = 6..12.
TEST(SlaveIkChainLength, EveryRuleConvergesOnEveryChainLength) {
  for (int n = 6; n <= kin::kMaxJoints; ++n) {
    const kin::ChainModel model = chainOf(n);
    std::mt19937 rng(static_cast<unsigned>(100 + n));
    for (SlaveIkMethod method : {SlaveIkMethod::kPseudoInverse, SlaveIkMethod::kDampedLeastSquares,
                                 SlaveIkMethod::kJacobianTranspose, SlaveIkMethod::kAdaptiveDamping}) {
      SlaveIk solver(model, paramsFor(method));
      int checked = 0;
      for (int trial = 0; trial < 40 && checked < 8; ++trial) {
        const kin::JointVector q_target = randomConfiguration(n, rng);
        // Away from singularities (where the pinv cut-off may rightly stop short).
        if (conditionNumber(model, q_target) > 15.0) continue;
        ++checked;
        kin::JointVector q = q_target;
        for (int k = 0; k < n; ++k) q[k] += std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
        const kin::Transform target = eePose(model, q_target);
        const SolveResult r = solver.solve(target, q);
        ASSERT_TRUE(q.allFinite());
        EXPECT_TRUE((q.array() >= -3.0).all() && (q.array() <= 3.0).all());
        EXPECT_EQ(r.status, SolveStatus::kConverged)
            << "n=" << n << " " << toString(method) << " trial " << trial;
        EXPECT_LE(r.residual, solver.params().tolerance);
        EXPECT_LT((eePose(model, q).translation() - target.translation()).norm(), 1e-4);
      }
      EXPECT_GE(checked, 5) << "n=" << n;
    }
  }
}

// On a redundant chain one pinv step is the minimum-norm solution J^+ e (computed here by a
// complete orthogonal decomposition), and one dls step is J^T (J J^T + lambda^2 I)^-1 e (eq 4.11).
TEST(SlaveIkChainLength, OneStepOnARedundantChainIsTheMinimumNormStep) {
  for (int n : {7, 9, 12}) {
    const kin::ChainModel model = chainOf(n);
    std::mt19937 rng(static_cast<unsigned>(7 * n));
    int checked = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const kin::JointVector q_target = randomConfiguration(n, rng);
      kin::JointVector seed = q_target;
      for (int k = 0; k < n; ++k) seed[k] += std::uniform_real_distribution<double>(-0.02, 0.02)(rng);
      const kin::Transform target = eePose(model, q_target);

      kin::ChainData data(model);
      kin::forwardKinematics(model, seed, data);
      kin::Jacobian jacobian;
      kin::jacobianBase(model, data, jacobian);
      SlaveIkParams p;
      Vector6d weight;
      weight << 1, 1, 1, p.orientation_weight, p.orientation_weight, p.orientation_weight;
      const Eigen::MatrixXd j = weight.asDiagonal() * jacobian;
      const Eigen::VectorXd e = kin::poseError(target, data.base_T_ee()).cwiseProduct(weight);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
      if (svd.singularValues()(0) / svd.singularValues()(5) > 15.0) continue;  // no cut-off
      ++checked;

      p.max_iterations = 1;
      p.max_step_rad = 10.0;
      p.method = SlaveIkMethod::kPseudoInverse;
      const Eigen::VectorXd pinv_step = j.completeOrthogonalDecomposition().solve(e);
      p.damping = 0.3;
      const Eigen::VectorXd dls_step =
          j.transpose() *
          (j * j.transpose() + p.damping * p.damping * Eigen::MatrixXd::Identity(6, 6)).ldlt().solve(e);
      for (SlaveIkMethod method : {SlaveIkMethod::kPseudoInverse, SlaveIkMethod::kDampedLeastSquares}) {
        p.method = method;
        const Eigen::VectorXd& expected = method == SlaveIkMethod::kPseudoInverse ? pinv_step : dls_step;
        kin::JointVector q = seed;
        SlaveIk solver(model, p);
        const SolveResult r = solver.solve(target, q);
        ASSERT_EQ(r.iterations, 1);
        const Eigen::VectorXd step = q - seed;
        EXPECT_LT((step - expected).norm(), 1e-9 * (1.0 + expected.norm()))
            << "n=" << n << " " << toString(method);
        EXPECT_NEAR(solver.minSingularValue(), svd.singularValues()(5), 1e-9);
      }
    }
    EXPECT_GE(checked, 3) << "n=" << n;
  }
}

TEST(SlaveIkChainLength, SolveOnTheLongestChainDoesNotAllocate) {
  const kin::ChainModel model = chainOf(kin::kMaxJoints);
  std::mt19937 rng(5);
  const kin::JointVector q_target = randomConfiguration(kin::kMaxJoints, rng);
  const kin::Transform target = eePose(model, q_target);
  for (SlaveIkMethod method : {SlaveIkMethod::kPseudoInverse, SlaveIkMethod::kDampedLeastSquares,
                               SlaveIkMethod::kJacobianTranspose, SlaveIkMethod::kAdaptiveDamping}) {
    SlaveIk solver(model, paramsFor(method));
    kin::JointVector q = kin::JointVector::Zero(kin::kMaxJoints);
    const test::AllocationScope scope;
    const SolveResult r = solver.solve(target, q);
    EXPECT_EQ(scope.allocations(), 0) << toString(method);
    EXPECT_GE(r.iterations, 1);
  }
}

}  // namespace
}  // namespace teleop::ik
