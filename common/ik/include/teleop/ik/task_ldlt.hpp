#pragma once
#include <Eigen/Core>

namespace teleop::ik {

/// LDL^T factorization (unit lower L, diagonal D, no pivoting) of A - shift * I for a symmetric
/// 6x6 A: the task-space systems of the slave IK, J_w J_w^T + lambda^2 I (eq 4.11) and the shifted
/// Gram matrices of smallestEigenvalue(). Fixed size, written out: about a third of the cost of
/// Eigen's LLT<Matrix6d> plus its solve on this size, and no square roots.
/// Real-time safe: no allocation, no exceptions.
class TaskLdlt {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /// Factors A - shift I, reading A's lower triangle only. Returns true when every pivot d_i is
  /// > 0, which (Sylvester's law of inertia) holds exactly when A - shift I is positive definite,
  /// i.e. when shift is below A's smallest eigenvalue. On false the factor is not usable.
  bool compute(const Matrix6d& a, double shift = 0.0);

  /// x = (A - shift I)^{-1} b. Precondition: compute() returned true.
  Vector6d solve(const Vector6d& b) const;

  /// tr((A - shift I)^{-1}) and tr((A - shift I)^{-2}): the sums over A's eigenvalues lambda_i of
  /// 1 / (lambda_i - shift) and 1 / (lambda_i - shift)^2. Precondition: compute() returned true.
  void inverseTraces(double& trace_inverse, double& trace_inverse_squared) const;

 private:
  Matrix6d l_;       ///< strictly lower part: L below the unit diagonal
  Vector6d d_;      ///< the pivots d_i
  Vector6d d_inv_;  ///< 1 / d_i
};

}  // namespace teleop::ik
