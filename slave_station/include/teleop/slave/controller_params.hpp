#pragma once
#include <array>
#include <chrono>

#include "teleop/ik/slave_ik_params.hpp"

namespace teleop::slave {

/// Largest breach_fault_count (the controller keeps that many breach times).
inline constexpr int kMaxBreachFaultCount = 100;

/// The slave controller's rules, in its own units: what SlaveController takes. The deployment's
/// slave_station section is these plus the shell's own keys (config::SlaveStationConfig derives
/// from this struct), so each default is stated here once; keys, bounds and meanings are in
/// common/config/src/parameter_table.cpp (docs/parameters.md).
struct ControllerParams {
  double rate_hz = 100.0;  ///< control and JointState publish rate
  ik::SlaveIkParams ik;    ///< DLS by default
  std::chrono::nanoseconds command_timeout{
      250'000'000};                  ///< no valid command for this long (monotonic): hold
  double max_resume_jump_m = 0.005;  ///< a target farther than this from the EE after a hold is refused
  double max_resume_angle_rad =
      0.05;                        ///< a target rotated more than this from the EE after a hold is refused
  double max_ee_speed_m_s = 0.25;  ///< commanded EE linear speed bound
  double max_ee_angular_speed_rad_s = 1.0;  ///< commanded EE angular speed bound
  std::chrono::nanoseconds ee_burst{
      100'000'000};                    ///< the target may run ahead of the speed bounds by this much
  double max_tracking_error_m = 0.05;  ///< target farther than this from the set-point EE: hold
  std::array<double, 3> workspace_min_m{0.2, -1.6, -0.8};  ///< target box, slave base frame
  std::array<double, 3> workspace_max_m{2.3, 1.6, 1.6};
  /// A measured joint farther than this [rad] from its set-point for divergence_fault_time
  /// latches a fault (a stuck valve, a displaced or sagging arm).
  double max_joint_divergence_rad = 0.05;
  std::chrono::nanoseconds divergence_fault_time{250'000'000};
  /// This many refused-unsafe commands (too fast, outside the workspace, tracking error) within
  /// breach_fault_window latch a fault (1..kMaxBreachFaultCount).
  int breach_fault_count = 3;
  std::chrono::nanoseconds breach_fault_window{10'000'000'000};
};

}  // namespace teleop::slave
