// TaskLdlt (the slave IK's 6x6 damped system) and smallestEigenvalue (its reported conditioning)
// against Eigen's dense solvers on random, singular and clustered Gram matrices.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "teleop/ik/smallest_eigenvalue.hpp"
#include "teleop/ik/task_ldlt.hpp"

namespace teleop::ik {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// J J^T of a 6xN matrix with N(0, 1) entries.
Matrix6d randomGram(std::mt19937& rng, int columns) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd j(6, columns);
  for (Eigen::Index k = 0; k < j.size(); ++k) j(k) = normal(rng);
  return j * j.transpose();
}

TEST(TaskLdlt, SolvesTheShiftedSystemLikeEigen) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix6d a = randomGram(rng, 6 + trial % 7);
    const double lambda2 = 0.0025 * (1 + trial % 3);
    Vector6d b;
    for (int i = 0; i < 6; ++i) b(i) = std::normal_distribution<double>(0.0, 1.0)(rng);
    TaskLdlt ldlt;
    ASSERT_TRUE(ldlt.compute(a, -lambda2));
    const Vector6d expected = (a + lambda2 * Matrix6d::Identity()).ldlt().solve(b);
    EXPECT_LT((ldlt.solve(b) - expected).norm(), 1e-10 * (1.0 + expected.norm()));
  }
}

TEST(TaskLdlt, RejectsAMatrixThatIsNotPositiveDefinite) {
  std::mt19937 rng(2);
  const Matrix6d a = randomGram(rng, 6);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(a, Eigen::EigenvaluesOnly);
  TaskLdlt ldlt;
  EXPECT_TRUE(ldlt.compute(a, 0.99 * eigen.eigenvalues()(0)));
  EXPECT_FALSE(ldlt.compute(a, 1.01 * eigen.eigenvalues()(0)));  // one eigenvalue of A - sI < 0
  EXPECT_FALSE(ldlt.compute(Matrix6d::Zero()));
  Matrix6d with_nan = a;
  with_nan(3, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ldlt.compute(with_nan));
}

TEST(TaskLdlt, InverseTracesAreTheSumsOverTheEigenvalues) {
  std::mt19937 rng(3);
  const Matrix6d a = randomGram(rng, 8);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(a, Eigen::EigenvaluesOnly);
  const double shift = 0.5 * eigen.eigenvalues()(0);
  TaskLdlt ldlt;
  ASSERT_TRUE(ldlt.compute(a, shift));
  double t1 = 0.0, t2 = 0.0;
  ldlt.inverseTraces(t1, t2);
  const Vector6d inverse = (eigen.eigenvalues().array() - shift).inverse();
  EXPECT_NEAR(t1, inverse.sum(), 1e-10 * inverse.sum());
  EXPECT_NEAR(t2, inverse.squaredNorm(), 1e-10 * inverse.squaredNorm());
}

TEST(SmallestEigenvalue, MatchesTheSymmetricEigenSolver) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 500; ++trial) {
    const Matrix6d a = randomGram(rng, 6 + trial % 7);
    const double expected = Eigen::SelfAdjointEigenSolver<Matrix6d>(a, Eigen::EigenvaluesOnly).eigenvalues()(0);
    EXPECT_NEAR(smallestEigenvalue(a), expected, 1e-12 * a.trace()) << "trial " << trial;
    // Started from a factorization the caller already has (A - shift I, shift below lambda_min).
    TaskLdlt ldlt;
    ASSERT_TRUE(ldlt.compute(a, -0.0025));
    EXPECT_NEAR(smallestEigenvalue(a, ldlt, -0.0025), expected, 1e-12 * a.trace()) << "trial " << trial;
  }
}

TEST(SmallestEigenvalue, SingularAndClusteredSpectra) {
  std::mt19937 rng(5);
  Eigen::MatrixXd j = Eigen::MatrixXd::Random(6, 7);
  j.row(5) = j.row(4);  // rank 5
  EXPECT_LT(smallestEigenvalue(j * j.transpose()), 1e-12);
  EXPECT_EQ(smallestEigenvalue(Matrix6d::Zero()), 0.0);
  // All six eigenvalues equal, and a near-double smallest pair.
  const Eigen::HouseholderQR<Matrix6d> qr(Matrix6d::Random());
  const Matrix6d q = qr.householderQ();
  EXPECT_NEAR(smallestEigenvalue(q * (2.0 * Matrix6d::Identity()) * q.transpose()), 2.0, 1e-12);
  Vector6d values;
  values << 0.04, 0.04 + 1e-9, 0.3, 1.0, 2.0, 4.0;
  EXPECT_NEAR(smallestEigenvalue(q * values.asDiagonal() * q.transpose()), 0.04, 1e-12);
}

}  // namespace
}  // namespace teleop::ik
