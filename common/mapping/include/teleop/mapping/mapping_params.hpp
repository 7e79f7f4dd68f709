#pragma once
#include <Eigen/Core>

namespace teleop::mapping {

/// Parameters of the CSPM scaling and indexing step (eq 4.3 and the index rotation).
/// Plain struct: validate once with validateMappingParams() at set-up, then trust it per cycle.
struct MappingParams {
  /// Translation part of C in eq 4.3: slave EE displacement per master EE displacement [m/m].
  /// The seed uses C = 1.
  double scale_translation = 1.0;
  /// Rotation part of C in eq 4.3: slave rotation angle per master rotation angle [rad/rad].
  /// The seed uses C = 1.
  double scale_rotation = 1.0;
  /// Orientation of the master base frame expressed in the slave base frame (maps master-base
  /// coordinates of a direction to slave-base coordinates). ASSUMPTION: identity by default; the
  /// seed does not give the relative placement of the two bases.
  Eigen::Matrix3d slave_base_R_master_base = Eigen::Matrix3d::Identity();
};

/// The one declared range of scale C (translation and rotation), applied to the deployment file,
/// to teleopctl and to a SET_SCALE command alike. ASSUMPTION: 1/100 to 100 covers micro- and
/// macro-manipulation; beyond it a master hand tremor or a 1 mm master move is a metre-scale
/// slave motion (the slave's own EE speed bounds hold it then, but such a scale is a mistake).
inline constexpr double kScaleMin = 0.01;
inline constexpr double kScaleMax = 100.0;

/// True when `scale` is a finite number in [kScaleMin, kScaleMax]. Real-time safe.
inline bool scaleInRange(double scale) { return scale >= kScaleMin && scale <= kScaleMax; }

/// Rotation matrix from fixed-axis roll, pitch, yaw [rad]: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch, double yaw);

/// Throws std::invalid_argument naming the offending field (scale_translation, scale_rotation,
/// slave_base_R_master_base) and its value. Scales must be in [kScaleMin, kScaleMax]; the index rotation
/// finite, orthonormal and proper (kin::isRotation: within kin::kRotationTolerance; the mapper re-orthonormalises the matrix it stores). Set-up only.
void validateMappingParams(const MappingParams& params);

}  // namespace teleop::mapping
