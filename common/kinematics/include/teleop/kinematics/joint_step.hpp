#pragma once
#include "teleop/kinematics/types.hpp"

namespace teleop::kin {

/// Scales `step` down as a whole (direction kept) so that no joint's |step_j| exceeds bound_j
/// (a bound of 0 stops that joint and so the whole step). Returns true when it scaled. `step` may
/// be a joint displacement [rad] or a rate [rad/s] with bounds of the same unit. Real-time safe.
bool scaleStepWithinBounds(JointVector& step, const JointVector& bound);

/// The same with one bound for every joint.
bool scaleStepWithinBound(JointVector& step, double bound);

}  // namespace teleop::kin
