#pragma once
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/ik/solve_result.hpp"
#include "teleop/ik/task_ldlt.hpp"
#include "teleop/ik/weighted_task.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::ik {

/// Inverse kinematics of a slave chain of 6 to kin::kMaxJoints joints (the Titan II has 6): iterates
/// the joint vector from a seed toward a full 6-D target pose (position and orientation) with the
/// update rule chosen in SlaveIkParams::method. On a chain of more than 6 joints every rule gives
/// the minimum-norm step (the redundancy is not used for a secondary task). See docs/ik_slave.md.
///
/// Every rule, each iteration: FK -> weighted error e_w -> Jacobian J_w (6xN, base frame) -> dq ->
/// scale dq so max |dq_i| <= max_step_rad -> q += dq -> clamp q to the model's position limits.
/// Stops when |e_w| <= tolerance, after max_iterations steps, or when the step vanishes.
///
/// The model and params are copied/validated at construction; all workspace lives in the object.
/// One object per thread (solve() uses the workspace).
class SlaveIk {
 public:
  /// Throws std::invalid_argument if params are invalid or the model has fewer than 6 joints (a
  /// full 6-D pose needs at least 6). Set-up only (allocates).
  SlaveIk(const kin::ChainModel& model, const SlaveIkParams& params);

  /// Moves q (in/out, [rad], seed on entry) toward a configuration whose EE pose is
  /// base_T_target (EE pose in the base frame). Real-time safe: no allocation, no exceptions.
  /// Rejected without touching q (status kNotConverged, iterations 0, residual +inf): wrong
  /// q.size(), non-finite q or target, or a target rotation that is not orthonormal.
  /// Otherwise q stays finite and within the position limits.
  /// Status: kConverged if |e_w| <= tolerance at the end; else kAtJointLimit if the last step was
  /// clamped by a position limit; else kDegraded if a cut-off, halving, damping or step clamp
  /// limited any step; else kNotConverged.
  /// The result's min_singular_value is that of pinv and adaptive_dls, which decompose J_w every
  /// iteration anyway (the smallest seen); dls and transpose need no decomposition and leave it
  /// NaN: minSingularValue() gives theirs when asked.
  SolveResult solve(const kin::Transform& base_T_target, kin::JointVector& q);

  /// Smallest singular value of J_w for the last solve(): its result's value for pinv and
  /// adaptive_dls; for dls and transpose that of the seed's J_w, computed on the first call after
  /// the solve (a station asks once per Status, so a control cycle does not pay for it).
  /// 0 after a rejected solve or before any. Real-time safe.
  double minSingularValue();

  const SlaveIkParams& params() const { return params_; }
  const kin::ChainModel& model() const { return task_.model(); }

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /// J_w J_w^T = U diag(sigma^2) U^T (sigma_sq_ ascending, eigen_ holding U): the rule of pinv only,
  /// which steps along U and drops directions by their singular values.
  void decomposeGram();
  /// Smallest singular value of J_w from J_w J_w^T (smallestEigenvalue: a few LDL^T factorizations,
  /// not an eigen-decomposition).
  double minSingularValueOfGram() const;

  // One step per rule, from error_w_ and jacobian_w_/gram_; each writes step_ and returns true
  // when damping, cut-off or halving limited it (dls: dampedStep() in solve()).
  bool pseudoInverseStep();
  /// lambda^2 of the dls rule (eq 4.11).
  double dlsLambda2() const { return params_.damping * params_.damping; }
  bool transposeStep();
  bool adaptiveDampingStep(double sigma_min);
  /// step_ = J_w^T (J_w J_w^T + lambda^2 I)^{-1} e_w (eq 4.11/4.12) through an LDL^T of the
  /// 6x6 system; false (step_ zero) if that system is not positive definite (lambda = 0 at a
  /// singularity).
  bool dampedStep(double lambda2);
  /// step_ = J_w^T U diag(gain) U^T e_w: with gain_i = 1 / sigma_i^2 this is J^+ e (eq 4.6).
  void stepAlongSingularDirections(const Vector6d& gain);

  SlaveIkParams params_;
  // Workspace (allocated here, reused by solve()).
  WeightedTask task_;  ///< e_w, J_w, J_w J_w^T and the limits
  Eigen::SelfAdjointEigenSolver<Matrix6d> eigen_;  ///< pinv only
  Vector6d sigma_sq_;  ///< pinv: eigenvalues of J_w J_w^T (squared singular values of J_w), ascending, >= 0
  TaskLdlt ldlt_;      ///< the damped system of dls and adaptive_dls
  Vector6d error_w_;
  kin::JointVector step_;
  double min_sigma_ = 0.0;       ///< the last solve's smallest singular value, once known
  Matrix6d seed_gram_;           ///< dls, transpose: J_w J_w^T at the last solve's seed
  bool seed_sigma_pending_ = false;  ///< min_sigma_ is still to be taken from seed_gram_
};

}  // namespace teleop::ik
