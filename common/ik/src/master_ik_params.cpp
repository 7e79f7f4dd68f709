#include "teleop/ik/master_ik_params.hpp"

#include "teleop/ik/enum_words.hpp"

#include <cmath>
#include <string>

namespace teleop::ik {
namespace {

/// The activation-rule fields every constraint has, against its kRuleRanges.
template <class Params>
void requireRule(const Params& p, const std::string& prefix) {
  const ActivationRuleRanges& r = Params::kRuleRanges;
  requireInRange(p.activation_margin, r.activation_margin, prefix + "activation_margin");
  requireInRange(p.release_margin, r.release_margin, prefix + "release_margin");
  requireInRange(p.gain, r.gain, prefix + "gain");
  requireInRange(p.correction_limit, r.correction_limit, prefix + "correction_limit");
  requireInRange(p.blend_width, r.blend_width, prefix + "blend_width");
}

}  // namespace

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
  requireInRange(joint_index, kJointIndexRange, "joint_limit.joint_index");
  requireOneOf(side, kJointLimitSides, "joint_limit.side");
  requireInRange(limit, kLimitRange, "joint_limit.limit");
  requireInRange(threshold, kThresholdRange, "joint_limit.threshold");
  requireRule(*this, "joint_limit.");
}

void ObstacleConstraintParams::validate() const {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(centre_base[i]))
      throwInvalidParam("obstacle.centre_base[" + std::to_string(i) + "]", centre_base[i], "finite");
  requireInRange(radius, kRadiusRange, "obstacle.radius");
  requireInRange(line_frame, kLineFrameRange, "obstacle.line_frame");
  requireInRange(point_distance, kPointDistanceRange, "obstacle.point_distance");
  requireRule(*this, "obstacle.");
}

void JointVolumeConstraintParams::validate() const {
  requireInRange(frame, kFrameRange, "joint_volume.frame");
  requireInRange(radius, kRadiusRange, "joint_volume.radius");
  requireRule(*this, "joint_volume.");
}

void MasterIkParams::validate() const {
  requireOneOf(law, kMasterIkLaws, "law");
  requireInRanges(*this, kMasterIkFields);
  requireOneOf(activation, kConstraintActivations, "activation");
  joint_limit.validate();
  obstacle.validate();
  joint_volume.validate();
}

}  // namespace teleop::ik
