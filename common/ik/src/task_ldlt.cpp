#include "teleop/ik/task_ldlt.hpp"

namespace teleop::ik {
namespace {
constexpr int kN = 6;
}  // namespace

// Fully unrolled, the loops' bounds are constants and every entry stays in a register: about half
// the time of the rolled loops on this size (measured with GCC 12 -O3).
#define TELEOP_UNROLL _Pragma("GCC unroll 6")

bool TaskLdlt::compute(const Matrix6d& a, double shift) {
  // Column by column (Eigen is column-major): l_(i, j) for i > j holds L_ij, and while column j
  // is formed, w(k) = L_jk d_k for k < j, so every entry is one dot product.
  TELEOP_UNROLL for (int j = 0; j < kN; ++j) {
    double w[kN];
    double d = a(j, j) - shift;
    TELEOP_UNROLL for (int k = 0; k < j; ++k) {
      w[k] = l_(j, k) * d_(k);
      d -= w[k] * l_(j, k);
    }
    if (!(d > 0.0)) return false;  // also false for NaN
    const double d_inv = 1.0 / d;
    d_(j) = d;
    d_inv_(j) = d_inv;
    TELEOP_UNROLL for (int i = j + 1; i < kN; ++i) {
      double s = a(i, j);
      TELEOP_UNROLL for (int k = 0; k < j; ++k) s -= l_(i, k) * w[k];
      l_(i, j) = s * d_inv;
    }
  }
  return true;
}

TaskLdlt::Vector6d TaskLdlt::solve(const Vector6d& b) const {
  Vector6d x = b;
  TELEOP_UNROLL for (int i = 1; i < kN; ++i)  // L y = b
    TELEOP_UNROLL for (int k = 0; k < i; ++k) x(i) -= l_(i, k) * x(k);
  x = x.cwiseProduct(d_inv_);  // D z = y
  TELEOP_UNROLL for (int i = kN - 2; i >= 0; --i)  // L^T x = z
    TELEOP_UNROLL for (int k = i + 1; k < kN; ++k) x(i) -= l_(k, i) * x(k);
  return x;
}

void TaskLdlt::inverseTraces(double& trace_inverse, double& trace_inverse_squared) const {
  // (A - sI)^{-1} = V^T D^{-1} V with V = L^{-1} (unit lower) and, with N = V V^T,
  // tr((A - sI)^{-1}) = sum_i N_ii / d_i and tr((A - sI)^{-2}) = sum_ik N_ik^2 / (d_i d_k).
  Matrix6d v = Matrix6d::Identity();
  TELEOP_UNROLL for (int j = 0; j < kN; ++j)  // column j of L^{-1}: forward substitution of e_j
    TELEOP_UNROLL for (int i = j + 1; i < kN; ++i) {
      double s = -l_(i, j);
      TELEOP_UNROLL for (int k = j + 1; k < i; ++k) s -= l_(i, k) * v(k, j);
      v(i, j) = s;
    }
  double t1 = 0.0, t2 = 0.0;
  TELEOP_UNROLL for (int i = 0; i < kN; ++i) {
    double row_norm2 = 0.0;
    TELEOP_UNROLL for (int j = 0; j <= i; ++j) row_norm2 += v(i, j) * v(i, j);
    t1 += row_norm2 * d_inv_(i);
    t2 += row_norm2 * row_norm2 * d_inv_(i) * d_inv_(i);  // (V V^T)_ii
    TELEOP_UNROLL for (int k = 0; k < i; ++k) {
      double n_ik = 0.0;
      TELEOP_UNROLL for (int j = 0; j <= k; ++j) n_ik += v(i, j) * v(k, j);
      t2 += 2.0 * n_ik * n_ik * d_inv_(i) * d_inv_(k);
    }
  }
  trace_inverse = t1;
  trace_inverse_squared = t2;
}

}  // namespace teleop::ik

#undef TELEOP_UNROLL
