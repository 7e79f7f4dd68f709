#pragma once
#include <Eigen/Core>

#include "teleop/ik/master_constraint.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::ik {

/// Joint volume limitation constraint, JVLC (section 4.3.4, chapter 6.1.3): the origin p_o of
/// frame `frame` (joint four's centre) stays within d_hat_o of its position c at setCentre().
/// Same row and error as the obstacle constraint (the squared-distance task 0.5 d_o^T d_o):
///   d_o = p_o - c,   e_o = 0.5 (d_hat_o^2 - d_o^T d_o),   row = d_o^T J_po   (eqs 4.25-4.28)
/// but the allowed side is flipped: the margin is d_hat_o - |d_o| (positive inside), so the
/// row switches in at the boundary from inside, where e_o < 0 pulls the point back in. The seed's
/// printed JVLC error d_hat_o - |d_o| has the same sign and zero; the squared form matches the row.
class JointVolumeConstraint {
 public:
  /// Throws std::invalid_argument if params are invalid or `frame` is not a frame of the model.
  JointVolumeConstraint(const kin::ChainModel& model, const JointVolumeConstraintParams& params);

  /// Fixes the sphere's centre c at the current position of the constrained point.
  /// Precondition: forwardKinematics() at the configuration that defines the centre.
  void setCentre(const kin::ChainData& data);
  /// c in the base frame [m].
  const Eigen::Vector3d& centre() const { return centre_base_; }
  /// p_o in the base frame [m]. Precondition: forwardKinematics().
  Eigen::Vector3d constrainedPoint(const kin::ChainData& data) const;

  /// Evaluates the row. Precondition: forwardKinematics() at the current q. Real-time safe.
  void evaluate(const kin::ChainModel& model, const kin::ChainData& data, ConstraintRow& out);

  const JointVolumeConstraintParams& params() const { return params_; }

 private:
  JointVolumeConstraintParams params_;
  Eigen::Vector3d centre_base_ = Eigen::Vector3d::Zero();
  kin::PointJacobian point_jacobian_;  // workspace, J_po
};

}  // namespace teleop::ik
