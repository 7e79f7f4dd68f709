#pragma once
#include <Eigen/Dense>

#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "teleop/kinematics/rigid_transform.hpp"

namespace teleop::ik {

/// The slave IK's task, shared by SlaveIk and PositionIk: the EE pose error and the base-frame
/// Jacobian weighted by W = diag(1, 1, 1, w, w, w) (w [m/rad] = orientation_weight, so one
/// residual in metres judges position and orientation), the 6x6 matrix J_w J_w^T the damped
/// rules solve with, and the joints' position limits. One object per thread. The per-iteration
/// calls are defined here so that they inline into the solvers' loops (measured: ~15 % of a step
/// when they were out of line).
class WeightedTask {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  static constexpr int kDim = 6;

  /// Throws std::invalid_argument naming `solver` for a chain of fewer than 6 joints. Set-up only.
  WeightedTask(const kin::ChainModel& model, double orientation_weight, const char* solver);

  /// The input a solve accepts: q of this chain's size and finite, and a rigid target (a rotation
  /// that is orthonormal). Real-time safe.
  bool accepts(const kin::Transform& base_T_target, const kin::JointVector& q) const {
    return q.size() == joint_count_ && q.allFinite() && kin::isRigidTransform(base_T_target);
  }
  /// e_w = W poseError(target, FK(q)) into `error_w` (FK into the workspace); returns |e_w|.
  /// The FK is kept: a call for the q of the previous call (a solve seeded with the last solve's
  /// result, as a tracking loop does every cycle) does not compute it again. Real-time safe.
  double error(const kin::Transform& base_T_target, const kin::JointVector& q, Vector6d& error_w) {
    if (!(fk_valid_ && q == fk_q_)) {
      kin::forwardKinematics(model_, q, data_);
      fk_q_ = q;
      fk_valid_ = true;
    }
    error_w = kin::poseError(base_T_target, data_.base_T_ee()).cwiseProduct(weight_);
    return error_w.norm();
  }
  /// J_w and J_w J_w^T at the configuration of the last error() call. Real-time safe.
  void formJacobian() {
    kin::jacobianBase(model_, data_, jacobian_);
    jacobian_w_ = weight_.asDiagonal() * jacobian_;
    gram_.noalias() = jacobian_w_ * jacobian_w_.transpose();
  }
  /// Brings q within the position limits; true if it was outside them. Real-time safe.
  bool clampToLimits(kin::JointVector& q) const {
    const bool outside = (q.array() < q_min_.array()).any() || (q.array() > q_max_.array()).any();
    q = q.cwiseMax(q_min_).cwiseMin(q_max_);
    return outside;
  }

  const kin::ChainModel& model() const { return model_; }
  const kin::Jacobian& jacobianW() const { return jacobian_w_; }
  const Matrix6d& gram() const { return gram_; }  ///< J_w J_w^T

 private:
  kin::ChainModel model_;
  int joint_count_;
  kin::JointVector q_min_, q_max_;
  Vector6d weight_;  ///< diag of W
  kin::ChainData data_;
  kin::JointVector fk_q_;  ///< the q data_ holds the FK of, when fk_valid_
  bool fk_valid_ = false;
  kin::Jacobian jacobian_;
  kin::Jacobian jacobian_w_;
  Matrix6d gram_;
};

}  // namespace teleop::ik
