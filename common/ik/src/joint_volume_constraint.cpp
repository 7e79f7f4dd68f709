#include "teleop/ik/joint_volume_constraint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "teleop/kinematics/jacobian.hpp"

namespace teleop::ik {

JointVolumeConstraint::JointVolumeConstraint(const kin::ChainModel& model,
                                             const JointVolumeConstraintParams& params)
    : params_(params) {
  params_.validate();
  if (params_.frame >= model.frameCount())
    throw std::invalid_argument("master IK params: 'joint_volume.frame' " + std::to_string(params_.frame) +
                                " is not a frame of '" + model.name() + "' (frames 0.." +
                                std::to_string(model.frameCount() - 1) + ")");
  point_jacobian_.setZero(3, model.jointCount());
}

void JointVolumeConstraint::setCentre(const kin::ChainData& data) { centre_base_ = constrainedPoint(data); }

Eigen::Vector3d JointVolumeConstraint::constrainedPoint(const kin::ChainData& data) const {
  return data.base_T_frame[static_cast<size_t>(params_.frame)].translation();
}

void JointVolumeConstraint::evaluate(const kin::ChainModel& model, const kin::ChainData& data,
                                     ConstraintRow& out) {
  const Eigen::Vector3d p_o = constrainedPoint(data);
  const Eigen::Vector3d d_o = p_o - centre_base_;  // eq 4.25 with c = the point at reset
  kin::pointJacobianBase(model, data, params_.frame, p_o, point_jacobian_);
  out.row = point_jacobian_.transpose() * d_o;  // eq 4.28
  out.distance = d_o.norm();
  // 1/|d_o|, bounded where the point sits on the centre (where the row vanishes anyway).
  out.dls_scale = 1.0 / std::max(out.distance, 1e-3);
  // Same task coordinate 0.5 d_o^T d_o and reference 0.5 d_hat^2 as the obstacle (eq 4.26,
  // consistent form); outside the sphere e_o < 0 drives |d_o| back down to d_hat.
  out.error = 0.5 * (params_.radius * params_.radius - d_o.squaredNorm());
  out.margin = params_.radius - out.distance;
  out.margin_sign = -1.0;  // margin shrinks as |d_o| grows
}

}  // namespace teleop::ik
