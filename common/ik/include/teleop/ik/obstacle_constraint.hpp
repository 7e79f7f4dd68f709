#pragma once
#include <Eigen/Core>

#include "teleop/ik/master_constraint.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::ik {

/// Obstacle avoidance by one point on the upper arm (section 4.3.3). The avoiding point p_o
/// lies point_distance from the base origin (the J1-J3 intersection) on the line to the origin of
/// frame line_frame (joint four's centre); both ends are fixed in that frame's link, so p_o is too.
///   d_o = p_o - c                                   (eq 4.25)
///   e_o = 0.5 (d_hat_o^2 - d_o^T d_o)               (eq 4.26, consistent form, see below)
///   row = J_do^T = d_o^T J_po                       (eq 4.28)
/// The seed prints e_o = 0.5 (d_hat_o - d_o^T d_o), which subtracts a squared distance from a
/// distance; the task coordinate whose Jacobian is d_o^T J_po is 0.5 d_o^T d_o, so its reference
/// is 0.5 d_hat_o^2. The margin is |d_o| - d_hat_o (positive outside the sphere).
class ObstacleConstraint {
 public:
  /// Throws std::invalid_argument if params are invalid, line_frame is not a frame of the model,
  /// or that frame's origin is at the base origin for q = 0 (no line to follow).
  ObstacleConstraint(const kin::ChainModel& model, const ObstacleConstraintParams& params);

  /// Position of the avoiding point p_o in the base frame [m]. Precondition: forwardKinematics().
  Eigen::Vector3d avoidingPoint(const kin::ChainData& data) const;

  /// Evaluates the row. Precondition: forwardKinematics() at the current q. Real-time safe.
  void evaluate(const kin::ChainModel& model, const kin::ChainData& data, ConstraintRow& out);

  const ObstacleConstraintParams& params() const { return params_; }

 private:
  ObstacleConstraintParams params_;
  kin::PointJacobian point_jacobian_;  // workspace, J_po
};

}  // namespace teleop::ik
