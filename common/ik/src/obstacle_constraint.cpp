#include "teleop/ik/obstacle_constraint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace teleop::ik {

ObstacleConstraint::ObstacleConstraint(const kin::ChainModel& model,
                                       const ObstacleConstraintParams& params)
    : params_(params) {
  params_.validate();
  if (params_.line_frame >= model.frameCount())
    throw std::invalid_argument("master IK params: 'obstacle.line_frame' " +
                                std::to_string(params_.line_frame) + " is not a frame of '" +
                                model.name() + "' (frames 0.." +
                                std::to_string(model.frameCount() - 1) + ")");
  kin::ChainData data(model);
  kin::forwardKinematics(model, kin::JointVector::Zero(model.jointCount()), data);
  if (data.base_T_frame[static_cast<size_t>(params_.line_frame)].translation().norm() < 1e-9)
    throw std::invalid_argument("master IK params: 'obstacle.line_frame' " +
                                std::to_string(params_.line_frame) +
                                " has its origin at the base origin: no upper-arm line");
  point_jacobian_.setZero(3, model.jointCount());
}

Eigen::Vector3d ObstacleConstraint::avoidingPoint(const kin::ChainData& data) const {
  // The base origin is the J1-J3 intersection (Table 3.1 has d = a = 0 in rows 1 and 2); the
  // line to joint four's centre keeps its length, so p_o is a fixed point of that link.
  const Eigen::Vector3d line_end = data.base_T_frame[static_cast<size_t>(params_.line_frame)].translation();
  return (params_.point_distance / line_end.norm()) * line_end;
}

void ObstacleConstraint::evaluate(const kin::ChainModel& model, const kin::ChainData& data,
                                  ConstraintRow& out) {
  const Eigen::Vector3d p_o = avoidingPoint(data);
  const Eigen::Vector3d d_o = p_o - params_.centre_base;  // eq 4.25
  kin::pointJacobianBase(model, data, params_.line_frame, p_o, point_jacobian_);
  out.row = point_jacobian_.transpose() * d_o;  // eq 4.28: J_do^T = d_o^T J_po
  out.distance = d_o.norm();
  // 1/|d_o|, bounded where the point sits on the centre (where the row vanishes anyway).
  out.dls_scale = 1.0 / std::max(out.distance, 1e-3);
  // eq 4.26 in the consistent form 0.5 (d_hat^2 - d_o^T d_o) (the seed mixes d_hat with a
  // squared distance): the reference of the task coordinate 0.5 d_o^T d_o.
  out.error = 0.5 * (params_.radius * params_.radius - d_o.squaredNorm());
  out.margin = out.distance - params_.radius;
  out.margin_sign = 1.0;  // margin grows with |d_o|, and row . q_dot = |d_o| d|d_o|/dt
}

}  // namespace teleop::ik
