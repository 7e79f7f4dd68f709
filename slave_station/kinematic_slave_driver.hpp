#pragma once
#include "joint_jam.hpp"
#include "sim_arm_settings.hpp"
#include "slave_driver.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// A purely kinematic arm, as the seed's RoboWorks simulation was (chapter 5, 6.1.3, 6.2): the
/// joints are at the set-point as soon as it is commanded (no servo lag, no rate limit beyond
/// the set-point limits the station already applied), so the Titan's EE error is the IK's own.
/// Deployment key `driver: kinematic` in the slave_station section. For tests it may start away
/// from the robot file's pose and jam a joint (SimArmSettings).
class KinematicSlaveDriver final : public SlaveDriver {
 public:
  explicit KinematicSlaveDriver(const SimArmSettings& arm);
  /// Starts at q0 [rad], no jam.
  explicit KinematicSlaveDriver(const kin::JointVector& q0) : KinematicSlaveDriver(SimArmSettings{q0}) {}

  /// q = q_setpoint (but a jammed joint); q_dot = (q - q_previous) / dt [rad/s].
  bool command(const kin::JointVector& q_setpoint, double dt) override;
  bool read(kin::JointVector& q, kin::JointVector& qdot) override;

 private:
  kin::JointVector q_;
  kin::JointVector qdot_;
  JointJam jam_;
};

}  // namespace teleop::slave
