#include "teleop/ik/master_ik_params.hpp"

#include "teleop/ik/enum_words.hpp"

#include <cmath>
#include <string>

namespace teleop::ik {
std::optional<MasterIkLaw> masterIkLawFromString(std::string_view name) { return words::valueOf(name, kMasterIkLawWords); }

std::optional<ConstraintActivation> constraintActivationFromString(std::string_view name) {
  return words::valueOf(name, kConstraintActivationWords);
}

void JointLimitConstraintParams::validate() const {
  requireOneOf(side, kJointLimitSideWords, "joint_limit.side");
  requireInRanges(*this, kJointLimitFields, "joint_limit.");
}

void ObstacleConstraintParams::validate() const {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(centre_base[i]))
      throwInvalidParam("obstacle.centre_base[" + std::to_string(i) + "]", centre_base[i], "finite");
  requireInRanges(*this, kObstacleFields, "obstacle.");
}

void JointVolumeConstraintParams::validate() const { requireInRanges(*this, kJointVolumeFields, "joint_volume."); }

void MasterIkParams::validate() const {
  requireOneOf(law, kMasterIkLawWords, "law");
  requireInRanges(*this, kMasterIkFields);
  requireOneOf(activation, kConstraintActivationWords, "activation");
  joint_limit.validate();
  obstacle.validate();
  joint_volume.validate();
}

}  // namespace teleop::ik
