#pragma once
#include "teleop/kinematics/types.hpp"
#include "teleop/mapping/mapping_status.hpp"

namespace teleop::mapping {

/// One cycle's Cartesian command for the slave, in the slave base frame. It carries the absolute
/// target and the twist, so a lost sample costs only freshness.
struct MappingOutput {
  MappingStatus status = MappingStatus::kDisengaged;
  /// Slave EE target pose in the slave base frame. When status is not kEngaged: the last engaged
  /// target (identity before the first engage), to be held, never followed.
  kin::Transform slave_base_T_target = kin::Transform::Identity();
  /// Slave EE twist in the slave base frame, linear [m/s] first, then angular [rad/s]; zero
  /// whenever status is not kEngaged and on the engage cycle itself.
  kin::Twist twist_slave_base = kin::Twist::Zero();
  /// Time since the previous accepted sample [s]; 0 when not engaged or on the engage cycle.
  double dt = 0.0;

  bool movesSlave() const { return status == MappingStatus::kEngaged; }
};

}  // namespace teleop::mapping
