#pragma once

namespace teleop::kin {

/// Limits of one revolute joint.
struct JointLimits {
  double position_min = 0.0;  ///< [rad]
  double position_max = 0.0;  ///< [rad]
  double velocity_max = 0.0;  ///< [rad/s], > 0
  /// [rad/s^2], > 0; 0: not declared (a chain for a station that bounds acceleration must declare
  /// it for every joint: ChainModel::hasAccelerationLimits()).
  double acceleration_max = 0.0;

  bool contains(double q) const { return q >= position_min && q <= position_max; }
};

}  // namespace teleop::kin
