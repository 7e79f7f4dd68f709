#include "teleop/ik/master_ik_params.hpp"

#include "teleop/ik/enum_words.hpp"

#include <cmath>
#include <string>

namespace teleop::ik {
const char* toString(MasterIkLaw law) {
  switch (law) {
    case MasterIkLaw::kJacobianTranspose: return "transpose";
    case MasterIkLaw::kDampedLeastSquares: return "dls";
  }
  return "unknown";
}

std::optional<MasterIkLaw> masterIkLawFromString(std::string_view name) { return fromWord(name, kMasterIkLaws); }

const char* toString(ConstraintActivation activation) {
  switch (activation) {
    case ConstraintActivation::kSwitch: return "switch";
    case ConstraintActivation::kBlend: return "blend";
  }
  return "unknown";
}

std::optional<ConstraintActivation> constraintActivationFromString(std::string_view name) {
  return fromWord(name, kConstraintActivations);
}

const char* toString(JointLimitSide side) {
  switch (side) {
    case JointLimitSide::kLower: return "lower";
    case JointLimitSide::kUpper: return "upper";
  }
  return "unknown";
}

void JointLimitConstraintParams::validate() const {
  requireOneOf(side, kJointLimitSides, "joint_limit.side");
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
  requireOneOf(law, kMasterIkLaws, "law");
  requireInRanges(*this, kMasterIkFields);
  requireOneOf(activation, kConstraintActivations, "activation");
  joint_limit.validate();
  obstacle.validate();
  joint_volume.validate();
}

}  // namespace teleop::ik
