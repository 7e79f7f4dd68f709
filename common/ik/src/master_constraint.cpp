#include "teleop/ik/master_constraint.hpp"

namespace teleop::ik {

const char* toString(MasterConstraint constraint) {
  switch (constraint) {
    case MasterConstraint::kNone: return "none";
    case MasterConstraint::kJointLimit: return "joint_limit";
    case MasterConstraint::kObstacle: return "obstacle";
    case MasterConstraint::kJointVolume: return "joint_volume";
  }
  return "unknown";
}

}  // namespace teleop::ik
