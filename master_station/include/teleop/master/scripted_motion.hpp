#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace teleop::master {

/// One straight piece of the master EE trajectory: constant linear velocity, orientation held.
struct TrajectorySegment {
  Eigen::Vector3d velocity_base = Eigen::Vector3d::Zero();  ///< [m/s], WAM base frame
  double duration_s = 0.0;                                  ///< [s]
};

/// The seed's autonomous mode (chapter 6) as the sim master driver plays it: a hold, the EE's
/// straight-line pieces from its initial pose, a hold. A scenario file is this plus its
/// constraint and slave settings (config::ScenarioConfig derives from this struct, so each
/// default is stated here once).
struct ScriptedMotion {
  double time_step_s = 0.01;   ///< the seed's 10 ms
  double start_delay_s = 0.5;  ///< hold before the motion starts [s]
  double settle_s = 1.0;       ///< hold after the motion ends [s]
  std::vector<TrajectorySegment> trajectory;

  double motionDuration() const {
    double total = 0.0;
    for (const TrajectorySegment& segment : trajectory) total += segment.duration_s;
    return total;
  }
  /// start_delay_s + motion + settle_s.
  double totalDuration() const { return start_delay_s + motionDuration() + settle_s; }
  /// Master EE displacement [m] from the initial pose at time t [s] since the scenario start.
  Eigen::Vector3d displacementAt(double t) const {
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
    double remaining = t - start_delay_s;
    for (const TrajectorySegment& segment : trajectory) {
      if (remaining <= 0.0) break;
      const double used = std::min(remaining, segment.duration_s);
      displacement += segment.velocity_base * used;
      remaining -= used;
    }
    return displacement;
  }
};

}  // namespace teleop::master
