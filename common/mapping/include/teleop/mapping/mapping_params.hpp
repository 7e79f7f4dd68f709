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

/// Largest deviation ||R^T R - I||_max and |det R - 1| accepted for slave_base_R_master_base.
/// ASSUMPTION: loose enough for matrices typed with 7 significant digits; the mapper
/// re-orthonormalises the matrix it stores.
constexpr double kIndexRotationTolerance = 1e-6;

/// Rotation matrix from fixed-axis roll, pitch, yaw [rad]: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch, double yaw);

/// Throws std::invalid_argument naming the offending field (scale_translation, scale_rotation,
/// slave_base_R_master_base) and its value. Scales must be finite and > 0; the index rotation
/// finite, orthonormal and proper (det +1) within kIndexRotationTolerance. Set-up only.
void validateMappingParams(const MappingParams& params);

}  // namespace teleop::mapping
