#pragma once
#include "joint_jam.hpp"
#include "sim_arm_settings.hpp"
#include "slave_driver.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::slave {

/// A simulated hydraulic arm: each joint follows its set-point with a first-order lag of time
/// constant tau, never faster than its velocity limit. For tests it may start away from the
/// robot file's pose and jam a joint (SimArmSettings).
class SimSlaveDriver final : public SlaveDriver {
 public:
  /// @param velocity_max each joint's [rad/s]; @param arm start joints [rad] and the optional jam;
  /// @param time_constant_s tau [s] (0: no lag).
  SimSlaveDriver(const kin::JointVector& velocity_max, const SimArmSettings& arm, double time_constant_s);
  SimSlaveDriver(const kin::ChainModel& model, const SimArmSettings& arm, double time_constant_s)
      : SimSlaveDriver(model.velocityMax(), arm, time_constant_s) {}
  /// Starts at q0 [rad], no jam.
  SimSlaveDriver(const kin::ChainModel& model, const kin::JointVector& q0, double time_constant_s)
      : SimSlaveDriver(model, SimArmSettings{q0}, time_constant_s) {}

  bool command(const kin::JointVector& q_setpoint, double dt) override;
  bool read(kin::JointVector& q, kin::JointVector& qdot) override;

 private:
  kin::JointVector velocity_max_;
  kin::JointVector q_;
  kin::JointVector qdot_;
  double time_constant_s_;
  JointJam jam_;
};

}  // namespace teleop::slave
