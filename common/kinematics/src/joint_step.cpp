#include "teleop/kinematics/joint_step.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::kin {

bool scaleStepWithinBounds(JointVector& step, const JointVector& bound) {
  double scale = 1.0;
  for (Eigen::Index j = 0; j < step.size(); ++j) {
    if (std::abs(step[j]) > bound[j]) scale = std::min(scale, bound[j] / std::abs(step[j]));
  }
  if (!(scale < 1.0)) return false;
  step *= scale;
  return true;
}

bool scaleStepWithinBound(JointVector& step, double bound) {
  const double largest = step.cwiseAbs().maxCoeff();
  if (!(largest > bound)) return false;
  step *= bound / largest;
  return true;
}

}  // namespace teleop::kin
