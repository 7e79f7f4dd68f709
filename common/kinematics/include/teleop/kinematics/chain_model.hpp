#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "teleop/kinematics/dh_row.hpp"
#include "teleop/kinematics/joint_limits.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::kin {

/// Constant description of a serial chain of revolute joints in standard D-H form.
/// Frame 0 is the base; frame k (k = 1..rowCount()) is the frame after row k; the last frame is
/// the end effector. Joint j rotates about the z axis of the frame before its row.
/// Construction validates the table and throws std::invalid_argument (set-up only).
class ChainModel {
 public:
  ChainModel(std::string name, std::vector<DhRow> rows, std::vector<JointLimits> limits);

  const std::string& name() const { return name_; }
  int jointCount() const { return joint_count_; }
  int rowCount() const { return static_cast<int>(rows_.size()); }
  /// Frames including the base: rowCount() + 1.
  int frameCount() const { return rowCount() + 1; }
  int eeFrame() const { return rowCount(); }
  const std::vector<DhRow>& rows() const { return rows_; }
  const DhRow& row(int k) const { return rows_[static_cast<size_t>(k)]; }
  const std::vector<JointLimits>& limits() const { return limits_; }
  const JointLimits& limits(int joint) const { return limits_[static_cast<size_t>(joint)]; }
  /// Index of the frame before joint j's row: joint j turns about that frame's z axis.
  int axisFrameOfJoint(int joint) const { return axis_frame_[static_cast<size_t>(joint)]; }
  /// Frame index by name ("base" or "0" is frame 0); -1 if there is none.
  int frameIndex(std::string_view frame_name) const;

  /// Per-row constants precomputed for forwardKinematics(): cos and sin of alpha, and the whole
  /// transform of a fixed row.
  double cosAlpha(int k) const { return row_constants_[static_cast<size_t>(k)].cos_alpha; }
  double sinAlpha(int k) const { return row_constants_[static_cast<size_t>(k)].sin_alpha; }
  const Transform& fixedTransform(int k) const { return row_constants_[static_cast<size_t>(k)].fixed; }

  /// Lower / upper position limits and velocity limits as vectors.
  JointVector positionMin() const;
  JointVector positionMax() const;
  JointVector velocityMax() const;
  /// Acceleration limits [rad/s^2] (0 for a joint that declares none).
  JointVector accelerationMax() const;
  /// True when every joint declares an acceleration limit.
  bool hasAccelerationLimits() const;

 private:
  std::string name_;
  std::vector<DhRow> rows_;
  std::vector<JointLimits> limits_;
  std::vector<int> axis_frame_;
  struct RowConstants {
    double cos_alpha = 1.0;
    double sin_alpha = 0.0;
    Transform fixed = Transform::Identity();  ///< prev_T_this of a fixed row
  };
  std::vector<RowConstants> row_constants_;
  int joint_count_ = 0;
};

}  // namespace teleop::kin
