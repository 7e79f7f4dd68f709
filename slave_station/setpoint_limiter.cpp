#include "setpoint_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "teleop/kinematics/joint_step.hpp"

namespace teleop::slave {

SetpointLimiter::SetpointLimiter(const kin::ChainModel& model)
    : position_min_(model.positionMin()),
      position_max_(model.positionMax()),
      velocity_max_(model.velocityMax()),
      acceleration_max_(model.accelerationMax()),
      q_(kin::JointVector::Zero(model.jointCount())),
      v_(kin::JointVector::Zero(model.jointCount())),
      desired_(kin::JointVector::Zero(model.jointCount())),
      bound_(kin::JointVector::Zero(model.jointCount())) {
  if (!model.hasAccelerationLimits()) {
    throw std::invalid_argument("robot '" + model.name() +
                                "': the slave needs acceleration_max_deg_s2 for every joint (robot file)");
  }
}

void SetpointLimiter::restAt(const kin::JointVector& q) {
  q_ = q.cwiseMax(position_min_).cwiseMin(position_max_);
  v_.setZero();
  previous_dt_ = 0.0;
}

bool SetpointLimiter::atRest() const { return (v_.array() == 0.0).all(); }

// Steps hold their velocity over their length, and the velocity may change between two steps by
// a times the time between their middles. After a step of length dt at speed v, the quickest stop
// over later steps of any lengths travels at most (v - a dt/2)^2 / (2a): its speeds lie on the
// ramp v - a (t - t_middle), and a midpoint sum of a ramp never exceeds the ramp's area. So the
// step may not pass the goal if v dt + (v - a dt/2)^2 / (2a) <= d, i.e. v <= sqrt(2 a d) - a dt/2
// (for d >= a dt^2 / 2). Closer than that, v = d/dt lands on the goal at a speed below a dt / 2,
// from which the next step, however short, may stop. (The bound of a fixed step length,
// a (-dt/2 + sqrt(dt^2/4 + 2d/a)), overshoots when the next step is shorter.)
double SetpointLimiter::stoppingSpeed(double distance, double a, double dt) {
  if (distance >= 0.5 * a * dt * dt) return std::sqrt(2.0 * a * distance) - 0.5 * a * dt;
  return distance / dt;
}

double SetpointLimiter::accelerationWindow(double dt) {
  const double window = 0.5 * (previous_dt_ + dt);
  previous_dt_ = dt;
  return window;
}

LimitedBy SetpointLimiter::track(const kin::JointVector& q_goal, double dt) {
  LimitedBy limited;
  if (!(dt > 0.0)) return limited;
  const double window = accelerationWindow(dt);
  // The step that reaches the goal now, slowed as a whole (so the joints keep the IK's direction
  // and arrive together) to what every joint may do: its velocity limit and its stopping speed.
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double error = q_goal[j] - q_[j];
    desired_[j] = error / dt;
    bound_[j] = std::min(velocity_max_[j], stoppingSpeed(std::abs(error), acceleration_max_[j], dt));
  }
  limited.velocity = kin::scaleStepWithinBounds(desired_, bound_);
  // The velocity change toward it, scaled as a whole within the acceleration limits: the joints
  // keep their proportions while they speed up or slow down together.
  double scale = 1.0;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double change = std::abs(desired_[j] - v_[j]);
    if (change > acceleration_max_[j] * window)
      scale = std::min(scale, acceleration_max_[j] * window / change);
  }
  limited.acceleration = scale < 1.0;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double error = q_goal[j] - q_[j];
    double v = scale < 1.0 ? v_[j] + scale * (desired_[j] - v_[j]) : desired_[j];
    // A joint the common scale leaves faster toward its goal than it could stop from, or moving
    // away from it (the goal jumped), changes at its own full rate instead: safety before the path.
    const double toward = error >= 0.0 ? v : -v;
    if (toward > bound_[j] || (toward < 0.0 && v != desired_[j])) {
      const double max_change = acceleration_max_[j] * window;
      v = v_[j] + std::clamp(desired_[j] - v_[j], -max_change, max_change);
    }
    v = std::clamp(v, -velocity_max_[j], velocity_max_[j]);
    // Landing on the goal exactly: the next step then finds the joint there and at rest.
    const bool lands = v == desired_[j] && !limited.velocity;
    v_[j] = v;
    q_[j] = lands ? q_goal[j] : q_[j] + v * dt;
  }
  advance(0.0);
  return limited;
}

void SetpointLimiter::brake(double dt) {
  if (!(dt > 0.0)) return;
  const double window = accelerationWindow(dt);
  // Every joint slows in proportion, so the set-point stops along the line it was moving on; the
  // joint that takes longest to stop decelerates at its limit, and all reach rest together.
  double cut = 1.0;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    if (v_[j] != 0.0) cut = std::min(cut, acceleration_max_[j] * window / std::abs(v_[j]));
  }
  const double keep = std::max(0.0, 1.0 - cut);
  for (Eigen::Index j = 0; j < q_.size(); ++j) v_[j] = keep > 0.0 ? v_[j] * keep : 0.0;
  advance(dt);
}

void SetpointLimiter::advance(double dt) {
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    q_[j] += v_[j] * dt;
    // The stopping speeds keep a joint that tracks a goal inside the limits from reaching them;
    // this only guards the position limits whatever happened before.
    if (q_[j] < position_min_[j] || q_[j] > position_max_[j]) {
      q_[j] = std::clamp(q_[j], position_min_[j], position_max_[j]);
      v_[j] = 0.0;
    }
  }
}

}  // namespace teleop::slave
