#include "teleop/ik/solve_result.hpp"

namespace teleop::ik {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kDegraded: return "degraded";
    case SolveStatus::kNotConverged: return "not_converged";
    case SolveStatus::kAtJointLimit: return "at_joint_limit";
  }
  return "unknown";
}

}  // namespace teleop::ik
