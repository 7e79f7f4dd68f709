#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/ik/solve_result.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::ik {

/// Inverse kinematics of a non-redundant 6-joint slave (the Titan II): iterates the joint vector
/// from a seed toward a full 6-D target pose (position and orientation) with the update rule
/// chosen in SlaveIkParams::method. See docs/ik_slave.md.
///
/// Every rule, each iteration: FK -> weighted error e_w -> Jacobian J_w (base frame) -> dq ->
/// scale dq so max |dq_i| <= max_step_rad -> q += dq -> clamp q to the model's position limits.
/// Stops when |e_w| <= tolerance, after max_iterations steps, or when the step vanishes.
///
/// The model and params are copied/validated at construction; all workspace lives in the object.
/// One object per thread (solve() uses the workspace).
class SlaveIk {
 public:
  /// Throws std::invalid_argument if params are invalid or the model does not have 6 joints.
  /// Set-up only (allocates).
  SlaveIk(const kin::ChainModel& model, const SlaveIkParams& params);

  /// Moves q (in/out, [rad], seed on entry) toward a configuration whose EE pose is
  /// base_T_target (EE pose in the base frame). Real-time safe: no allocation, no exceptions.
  /// Rejected without touching q (status kNotConverged, iterations 0, residual +inf): wrong
  /// q.size(), non-finite q or target, or a target rotation that is not orthonormal.
  /// Otherwise q stays finite and within the position limits.
  /// Status: kConverged if |e_w| <= tolerance at the end; else kAtJointLimit if the last step was
  /// clamped by a position limit; else kDegraded if a cut-off, halving, damping or step clamp
  /// limited any step; else kNotConverged.
  SolveResult solve(const kin::Transform& base_T_target, kin::JointVector& q);

  const SlaveIkParams& params() const { return params_; }
  const kin::ChainModel& model() const { return model_; }

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /// Weighted error e_w and its norm at q (forward kinematics into data_).
  double taskError(const kin::Transform& base_T_target, const kin::JointVector& q);
  enum class Decomposition { kNone, kSingularValues, kFull };
  /// Fills jacobian_w_ (weighted) at the current data_, and svd_ as asked.
  void weightedJacobian(Decomposition decomposition);

  // One step per rule, from error_w_ and jacobian_w_/svd_; each writes step_ and returns true
  // when damping, cut-off or halving limited it.
  bool pseudoInverseStep();
  bool dampedLeastSquaresStep();
  bool transposeStep();
  bool adaptiveDampingStep();

  kin::ChainModel model_;
  SlaveIkParams params_;
  kin::JointVector q_min_, q_max_;
  Vector6d task_weight_;  ///< diag(1, 1, 1, w, w, w)

  // Workspace (allocated here, reused by solve()).
  kin::ChainData data_;
  kin::Jacobian jacobian_;
  Matrix6d jacobian_w_;
  Eigen::JacobiSVD<Matrix6d> svd_;
  Eigen::LLT<Matrix6d> llt_;
  Vector6d error_w_;
  Vector6d step_;
};

}  // namespace teleop::ik
