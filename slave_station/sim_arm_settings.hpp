#pragma once
#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// How a simulated arm (sim and kinematic drivers) starts and, for tests, fails. Deployment keys
/// slave_station.sim_start_deg, sim_jam_joint, sim_jam_after_s (test use).
struct SimArmSettings {
  kin::JointVector q_start;  ///< [rad], within the joint limits
  int jam_joint = -1;        ///< 0-based joint that freezes (a stuck hydraulic valve); -1: none
  double jam_after_s = 0.0;  ///< [s] of driver time after the arm's first motion
};

}  // namespace teleop::slave
