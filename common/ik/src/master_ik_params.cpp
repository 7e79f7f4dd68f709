#include "teleop/ik/master_ik_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teleop::ik {
namespace {

void require(bool ok, const std::string& field, const char* expected) {
  if (!ok) throw std::invalid_argument("master IK params: '" + field + "' must be " + expected);
}

bool finite(double v) { return std::isfinite(v); }

void require(double value, const ParamRange& range, const std::string& field) {
  if (!range.contains(value)) throw std::invalid_argument("master IK params: '" + field + "' must be " + range.text());
}

void requireMargins(const std::string& prefix, double activation_margin, double release_margin) {
  require(finite(activation_margin) && activation_margin <= 0.0, prefix + "activation_margin",
          "finite and <= 0 (a row switched in before its threshold would pull towards it)");
  require(finite(release_margin) && release_margin >= 0.0, prefix + "release_margin",
          "finite and >= 0");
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
  if (name == "transpose") return MasterIkLaw::kJacobianTranspose;
  if (name == "dls") return MasterIkLaw::kDampedLeastSquares;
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
  if (name == "switch") return ConstraintActivation::kSwitch;
  if (name == "blend") return ConstraintActivation::kBlend;
  return std::nullopt;
}

const char* toString(JointLimitSide side) {
  switch (side) {
    case JointLimitSide::kLower: return "lower";
    case JointLimitSide::kUpper: return "upper";
  }
  return "unknown";
}

std::optional<JointLimitSide> jointLimitSideFromString(std::string_view name) {
  if (name == "lower") return JointLimitSide::kLower;
  if (name == "upper") return JointLimitSide::kUpper;
  return std::nullopt;
}

void JointLimitConstraintParams::validate() const {
  require(joint_index >= 0, "joint_limit.joint_index", ">= 0");
  require(finite(limit), "joint_limit.limit", "finite");
  require(finite(threshold) && threshold >= 0.0, "joint_limit.threshold", "finite and >= 0");
  requireMargins("joint_limit.", activation_margin, release_margin);
  require(finite(gain) && gain > 0.0, "joint_limit.gain", "finite and > 0");
  require(finite(correction_limit) && correction_limit >= 0.0, "joint_limit.correction_limit", "finite and >= 0");
  require(finite(blend_width) && blend_width > 0.0, "joint_limit.blend_width", "finite and > 0");
}

void ObstacleConstraintParams::validate() const {
  require(centre_base.allFinite(), "obstacle.centre_base", "finite");
  require(finite(radius) && radius > 0.0, "obstacle.radius", "finite and > 0");
  require(line_frame >= 1, "obstacle.line_frame", ">= 1");
  require(finite(point_distance) && point_distance >= 0.0, "obstacle.point_distance",
          "finite and >= 0");
  requireMargins("obstacle.", activation_margin, release_margin);
  require(finite(gain) && gain > 0.0, "obstacle.gain", "finite and > 0");
  require(finite(correction_limit) && correction_limit >= 0.0, "obstacle.correction_limit", "finite and >= 0");
  require(finite(blend_width) && blend_width > 0.0, "obstacle.blend_width", "finite and > 0");
}

void JointVolumeConstraintParams::validate() const {
  require(frame >= 1, "joint_volume.frame", ">= 1");
  require(finite(radius) && radius > 0.0, "joint_volume.radius", "finite and > 0");
  requireMargins("joint_volume.", activation_margin, release_margin);
  require(finite(gain) && gain > 0.0, "joint_volume.gain", "finite and > 0");
  require(finite(correction_limit) && correction_limit >= 0.0, "joint_volume.correction_limit", "finite and >= 0");
  require(finite(blend_width) && blend_width > 0.0, "joint_volume.blend_width", "finite and > 0");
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
