#pragma once

namespace teleop::ik {

/// Outcome of one IK solve. The loop reads this instead of catching exceptions.
enum class SolveStatus {
  kConverged,     ///< residual within tolerance
  kDegraded,      ///< step taken but limited (damping, cut-off or step clamp near a singularity)
  kNotConverged,  ///< iteration budget used up before reaching the tolerance
  kAtJointLimit,  ///< the solution was clamped to a joint position limit
};

/// Human-readable name of a status, for logs and status topics.
const char* toString(SolveStatus status);

/// Result of a solve. Joint outputs are always finite; on failure they are left at the seed.
struct SolveResult {
  SolveStatus status = SolveStatus::kNotConverged;
  double residual = 0.0;            ///< weighted norm of the final 6-D task error
  int iterations = 0;               ///< iterations (IK steps) used
  double min_singular_value = 0.0;  ///< smallest singular value of the task Jacobian seen
};

}  // namespace teleop::ik
