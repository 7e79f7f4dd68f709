#pragma once
#include "teleop/kinematics/types.hpp"
#include "teleop/mapping/mapping_output.hpp"
#include "teleop/mapping/mapping_params.hpp"
#include "teleop/mapping/mapping_status.hpp"

namespace teleop::mapping {

/// CSPM step with indexing and clutch (eqs 4.2-4.3). Pure state machine: no I/O, no clock.
///
/// Frames: master poses are master_base_T_ee (WAM EE in the WAM base frame); slave poses and
/// every output are in the slave base frame. While engaged,
///   target(t) = slaveTarget(slave_anchor, master_anchor, master(t))
/// where the anchors are the master and slave EE poses recorded by engage(). Disengaging and
/// re-engaging re-anchors, so the target does not jump however far the master moved meanwhile.
/// The output twist is the rate of the target between consecutive accepted samples, which equals
/// scaledTwist() (eq 4.2 then 4.3) exactly for the translation, and for the rotation whenever
/// scale_rotation == 1 (or the master turns about a fixed axis).
///
/// update(), engage() and disengage() are real-time safe: no allocation, no exceptions; bad
/// input returns a rejected status and leaves the state unchanged.
class CartesianMapper {
 public:
  /// Validates `params` (throws std::invalid_argument naming the field). Starts disengaged.
  explicit CartesianMapper(const MappingParams& params);

  /// Changes scales or index rotation. If engaged, re-anchors at the last target and the last
  /// accepted master pose, so the target does not jump. Throws std::invalid_argument on bad
  /// params (state unchanged). Not real-time safe (builds an error message on failure).
  void setParams(const MappingParams& params);
  const MappingParams& params() const { return params_; }

  /// Closes the clutch: records master_base_T_ee and slave_base_T_ee (the slave EE pose at this
  /// instant, slave base frame; pass lastTarget() to continue exactly where the commands left
  /// off) as anchors, at sample time `time` [s]. Output: target = slave anchor, zero twist.
  /// Engaging while engaged re-anchors. On rejected input the state is unchanged.
  MappingStatus engage(const kin::Transform& master_base_T_ee, const kin::Transform& slave_base_T_ee,
                       double time, MappingOutput& output);

  /// Opens the clutch: later updates output kDisengaged until the next engage().
  void disengage();

  /// One cycle: master EE pose sampled at `time` [s] (source time of the master sample).
  /// dt = time - time of the last accepted sample must be > 0 (stale, repeated and out-of-order
  /// samples are rejected). Rejected or disengaged: holds the last target with zero twist.
  MappingStatus update(const kin::Transform& master_base_T_ee, double time, MappingOutput& output);

  bool engaged() const { return engaged_; }
  /// Last target output while engaged (identity before the first engage), slave base frame.
  const kin::Transform& lastTarget() const { return last_target_; }

 private:
  void holdOutput(MappingStatus status, MappingOutput& output) const;

  MappingParams params_;
  bool engaged_ = false;
  kin::Transform master_base_T_anchor_ = kin::Transform::Identity();
  kin::Transform slave_base_T_anchor_ = kin::Transform::Identity();
  kin::Transform master_base_T_last_ = kin::Transform::Identity();
  kin::Transform last_target_ = kin::Transform::Identity();
  double last_time_ = 0.0;
};

}  // namespace teleop::mapping
