#pragma once
#include <Eigen/Core>

#include "teleop/ik/task_ldlt.hpp"

namespace teleop::ik {

/// Smallest eigenvalue of a symmetric positive semi-definite 6x6 matrix (lower triangle read),
/// e.g. sigma_min^2 of J_w from the Gram matrix J_w J_w^T. 0 when the matrix is not positive
/// definite (singular, or indefinite by rounding). Accurate to a few units of rounding of the
/// matrix's largest eigenvalue.
///
/// Laguerre's iteration on the characteristic polynomial, whose roots are all real: from a shift
/// s below the smallest root it steps to s + 6 / (G + sqrt(5 (6 H - G^2))) with
/// G = tr((A - sI)^{-1}), H = tr((A - sI)^{-2}) (TaskLdlt::inverseTraces), never past the smallest
/// root and cubically convergent to it; 2-4 LDL^T factorizations instead of a full symmetric
/// eigen-decomposition. Real-time safe: no allocation, no exceptions.
double smallestEigenvalue(const Eigen::Matrix<double, 6, 6>& a);

/// The same, starting from a factorization the caller already has: `ldlt` holds A - shift I for
/// a shift below A's smallest eigenvalue (e.g. the damped system J J^T + lambda^2 I, shift
/// -lambda^2), which saves one factorization. `ldlt` is overwritten.
double smallestEigenvalue(const Eigen::Matrix<double, 6, 6>& a, TaskLdlt& ldlt, double shift);

}  // namespace teleop::ik
