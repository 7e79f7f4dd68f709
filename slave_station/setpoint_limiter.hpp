#pragma once
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::slave {

/// Which limits acted on one step of the set-point.
struct LimitedBy {
  bool velocity = false;      ///< the velocity limit or the stopping distance slowed the step
  bool acceleration = false;  ///< a joint's velocity change was cut to its acceleration limit
};

/// The slave set-point as a moving state (joints q [rad] and velocities v [rad/s]) that only
/// moves as the arm can: per joint |v| <= velocity_max, |dv| <= acceleration_max times the time
/// between the middles of two consecutive steps, never so fast that the joint could not stop at
/// its goal with that acceleration (whatever lengths the following steps have, so a stop neither
/// overshoots nor oscillates), and always inside the position limits.
///
/// A step of length dt holds the velocity v over dt: q += v dt. Real-time safe.
class SetpointLimiter {
 public:
  /// Throws std::invalid_argument if the model declares no acceleration limit for some joint.
  explicit SetpointLimiter(const kin::ChainModel& model);

  /// At rest at q (clamped into the position limits).
  void restAt(const kin::JointVector& q);

  /// One step of dt [s] toward q_goal (inside the position limits): the step that reaches the
  /// goal now, slowed as a whole (its direction kept) to the velocity limits and the stopping
  /// speeds; the velocity change toward it scaled as a whole within the acceleration limits, but
  /// a joint then too fast to stop at its goal, or moving away from it, changes at its own full
  /// rate. dt <= 0: no step.
  LimitedBy track(const kin::JointVector& q_goal, double dt);
  /// One step of a stop along the line of motion: every joint slows in proportion, the one that
  /// takes longest at its acceleration limit, and all come to rest together.
  void brake(double dt);

  const kin::JointVector& position() const { return q_; }
  const kin::JointVector& velocity() const { return v_; }
  /// Every joint's velocity exactly 0.
  bool atRest() const;

  /// Fastest speed [rad/s] for a step of dt from which a joint with acceleration limit a still
  /// stops within `distance` [rad], for any lengths of the later steps.
  static double stoppingSpeed(double distance, double a, double dt);

 private:
  /// Time [s] between the middles of the previous step and this one: the velocity may change by
  /// acceleration_max times this.
  double accelerationWindow(double dt);
  /// Applies velocity v_ over dt, inside the position limits.
  void advance(double dt);

  kin::JointVector position_min_, position_max_;
  kin::JointVector velocity_max_, acceleration_max_;
  kin::JointVector q_, v_;
  kin::JointVector desired_, bound_;  // workspace of track()
  double previous_dt_ = 0.0;
};

}  // namespace teleop::slave
