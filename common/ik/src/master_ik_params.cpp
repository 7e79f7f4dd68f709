#include "teleop/ik/master_ik_params.hpp"

#include <stdexcept>
#include <string>

namespace teleop::ik {
namespace {

void require(bool ok, const std::string& field, const char* expected) {
  if (!ok) throw std::invalid_argument("master IK params: '" + field + "' must be " + expected);
}

void require(double value, const ParamRange& range, const std::string& field) {
  if (!range.contains(value)) throw std::invalid_argument("master IK params: '" + field + "' must be " + range.text());
}

/// The activation-rule fields every constraint has, against its kRuleRanges.
template <class Params>
void requireRule(const Params& p, const std::string& prefix) {
  const ActivationRuleRanges& r = Params::kRuleRanges;
  require(p.activation_margin, r.activation_margin, prefix + "activation_margin");
  require(p.release_margin, r.release_margin, prefix + "release_margin");
  require(p.gain, r.gain, prefix + "gain");
  require(p.correction_limit, r.correction_limit, prefix + "correction_limit");
  require(p.blend_width, r.blend_width, prefix + "blend_width");
}

}  // namespace

const char* toString(MasterIkLaw law) {
  switch (law) {
    case MasterIkLaw::kJacobianTranspose: return "transpose";
    case MasterIkLaw::kDampedLeastSquares: return "dls";
  }
  return "unknown";
}

std::optional<MasterIkLaw> masterIkLawFromString(std::string_view name) {
  for (MasterIkLaw law : kMasterIkLaws)
    if (name == toString(law)) return law;
  return std::nullopt;
}

const char* toString(ConstraintActivation activation) {
  switch (activation) {
    case ConstraintActivation::kSwitch: return "switch";
    case ConstraintActivation::kBlend: return "blend";
  }
  return "unknown";
}

std::optional<ConstraintActivation> constraintActivationFromString(std::string_view name) {
  for (ConstraintActivation activation : kConstraintActivations)
    if (name == toString(activation)) return activation;
  return std::nullopt;
}

const char* toString(JointLimitSide side) {
  switch (side) {
    case JointLimitSide::kLower: return "lower";
    case JointLimitSide::kUpper: return "upper";
  }
  return "unknown";
}

void JointLimitConstraintParams::validate() const {
  require(joint_index, kJointIndexRange, "joint_limit.joint_index");
  require(limit, kLimitRange, "joint_limit.limit");
  require(threshold, kThresholdRange, "joint_limit.threshold");
  requireRule(*this, "joint_limit.");
}

void ObstacleConstraintParams::validate() const {
  require(centre_base.allFinite(), "obstacle.centre_base", "finite");
  require(radius, kRadiusRange, "obstacle.radius");
  require(line_frame, kLineFrameRange, "obstacle.line_frame");
  require(point_distance, kPointDistanceRange, "obstacle.point_distance");
  requireRule(*this, "obstacle.");
}

void JointVolumeConstraintParams::validate() const {
  require(frame, kFrameRange, "joint_volume.frame");
  require(radius, kRadiusRange, "joint_volume.radius");
  requireRule(*this, "joint_volume.");
}

void MasterIkParams::validate() const {
  require(law == MasterIkLaw::kJacobianTranspose || law == MasterIkLaw::kDampedLeastSquares, "law",
          "transpose or dls");
  require(alpha, kAlphaRange, "alpha");
  require(position_gain, kPositionGainRange, "position_gain");
  require(orientation_gain, kOrientationGainRange, "orientation_gain");
  require(substeps, kSubstepsRange, "substeps");
  require(damping, kDampingRange, "damping");
  require(constraint_weight, kConstraintWeightRange, "constraint_weight");
  require(velocity_limit_scale, kVelocityLimitScaleRange, "velocity_limit_scale");
  require(max_ee_speed, kMaxEeSpeedRange, "max_ee_speed");  // 0: no bound
  require(activation == ConstraintActivation::kSwitch || activation == ConstraintActivation::kBlend, "activation",
          "switch or blend");
  require(position_tolerance, kPositionToleranceRange, "position_tolerance");
  require(orientation_tolerance, kOrientationToleranceRange, "orientation_tolerance");
  joint_limit.validate();
  obstacle.validate();
  joint_volume.validate();
}

}  // namespace teleop::ik
