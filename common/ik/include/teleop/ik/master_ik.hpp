#pragma once
#include <algorithm>
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "teleop/ik/joint_limit_constraint.hpp"
#include "teleop/ik/joint_volume_constraint.hpp"
#include "teleop/ik/master_constraint.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/ik/obstacle_constraint.hpp"
#include "teleop/ik/solve_result.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::ik {

/// Outcome of one MasterIk::step().
struct MasterIkResult {
  /// status, residual |[e_p; e_r]| (unweighted, [m] and [rad] mixed) after the step, sub-steps
  /// taken, smallest singular value of the 6xN EE Jacobian at the start of the step [m or rad units of J].
  SolveResult solve;
  /// True when the inputs (pose, dt or q) were not finite or not valid: q was left untouched.
  bool input_rejected = false;
  /// Constraint whose row was in J_e at the end of the step (at most one, see MasterIk).
  MasterConstraint active_constraint = MasterConstraint::kNone;
  /// Distance of the active constraint (same value as the matching field below), 0 if none.
  double constraint_distance = 0.0;
  /// Enabled constraints that asked to switch in but could not, because another was active.
  int blocked_constraints = 0;
  /// Per-constraint distances after the step (0 when that constraint is disabled):
  double joint_limit_margin = 0.0;     ///< d_q: constrained joint's distance to its limit [rad]
  double obstacle_distance = 0.0;      ///< |p_o - c|: avoiding point to the sphere's centre [m]
  double joint_volume_distance = 0.0;  ///< joint four's distance from the JVLC centre [m]
  /// Smallest singular value of the extended Jacobian J_e = [J; J_c] at the start of the step,
  /// with the row of the first enabled constraint (active or not) scaled as the DLS law scales it
  /// (unit direction for the spheres, u_i for the joint), so it measures whether the constraint
  /// and the EE task can be met together there (0: the row lies in the span of J's rows).
  /// 0 when no constraint is enabled.
  double extended_min_singular_value = 0.0;
  /// Weight of the active row (1 when switched in, 0..1 while blending in, 0 when none).
  double constraint_weight = 0.0;
  /// True when the EE speed bound (max_ee_speed) scaled q_dot in some sub-step.
  bool ee_speed_bounded = false;
  /// EE errors after the step: |p_d - p| [m] and |rotvec(R_d R^T)| [rad], base frame.
  double position_error = 0.0;
  double orientation_error = 0.0;
};

/// Closed-loop IK of the 7-DOF master (WAM + gimbal) with the extended Jacobian (section 4.3):
///   y = [x; x_c],  J_e = [J; J_c],  e_y = [e; e_c]                     (eqs 4.29-4.33)
///   q_dot = alpha J_e^T K e_y                                        (eq 4.31, default law)
///   q_dot = alpha J_e^T (J_e J_e^T + lambda^2 I)^-1 K e_y             (DLS law, option)
/// with e = poseError(desired, FK(q)) (eq 4.15, orientation on SO(3)), K = diag(k_p I3, k_r I3,
/// k_c), and J_c / e_c the row of at most one active constraint. The task is 6-D and the chain
/// has 7 joints, so n - m = 1 constraint may be active at once. When several are enabled, the
/// first to reach its threshold switches in; the others are ignored (counted in
/// MasterIkResult::blocked_constraints) until it is released, so they may be violated meanwhile;
/// if several reach their thresholds in the same sub-step, the priority is joint limit, then
/// obstacle, then JVLC.
///
/// Construction and reset() are set-up calls; step() is real-time safe: no allocation, no
/// exceptions, never NaN, joint velocities bounded by the model's limits.
class MasterIk {
 public:
  /// Copies the model; throws std::invalid_argument if params are invalid for it.
  MasterIk(const kin::ChainModel& model, const MasterIkParams& params);

  /// Starts a trajectory at q0: clears the active constraint and fixes the JVLC centre at the
  /// position of joint four's centre (the origin of frame joint_volume.frame) at q0.
  /// Returns false (and changes nothing) if q0 has the wrong size or is not finite.
  bool reset(const kin::JointVector& q0);

  /// One control cycle: integrates q_dot over dt [s] in params().substeps explicit Euler
  /// sub-steps towards the EE pose base_T_desired (base frame), then clamps q to the model's
  /// position limits. If base_T_desired is not a finite rigid transform, dt is not finite and
  /// > 0, or q is not finite with the model's size, returns input_rejected with q untouched.
  /// Calls reset(q) first if reset() was never called.
  MasterIkResult step(const kin::Transform& base_T_desired, double dt, kin::JointVector& q);

  const MasterIkParams& params() const { return params_; }
  const kin::ChainModel& model() const { return model_; }
  /// The JVLC centre c in the base frame [m] (valid after reset()).
  const Eigen::Vector3d& jointVolumeCentre() const { return joint_volume_.centre(); }
  /// The obstacle's avoiding point p_o [m] at q (set-up/diagnostic helper; real-time safe).
  Eigen::Vector3d avoidingPoint(const kin::JointVector& q);
  /// Joint four's centre [m] at q (the JVLC's constrained point).
  Eigen::Vector3d jointVolumePoint(const kin::JointVector& q);

 private:
  using ExtendedJacobian = Eigen::Matrix<double, 7, Eigen::Dynamic, 0, 7, kin::kMaxJoints>;
  using ExtendedVector = Eigen::Matrix<double, 7, 1>;
  using ExtendedSquare = Eigen::Matrix<double, 7, 7>;

  /// The per-step gains: K entries after the DLS cap, the sub-step, the law and activation.
  struct StepGains {
    double h = 0.0;      ///< sub-step [s]
    double alpha = 0.0;  ///< alpha of eq 4.31
    bool dls = false, blend = false;
    double k_p = 0.0, k_r = 0.0;
    /// A row's K entry k as the law uses it. DLS: alpha k h is the fraction of the row's error
    /// removed per sub-step; capping it at 1 (a full Newton step) keeps the explicit integration
    /// from overshooting whatever dt is.
    double of(double k) const { return dls ? std::min(alpha * k, 1.0 / h) : k; }
  };
  /// One sub-step's joint rate into q_dot_ at the current data_ / jacobian_ (pose error e):
  /// the task alone (eq 4.18), the activation rule, and with an active row the extended
  /// Jacobian (eqs 4.29-4.33). Sets the row's weight and the rows the rule kept out.
  void substepRate(const kin::Twist& e, const StepGains& gains, double& weight, int& blocked);
  /// Bounds q_dot_ by the velocity limits (direction kept) and the EE speed; true when the
  /// velocity bound scaled it, ee_bounded when the EE bound did.
  bool boundRate(const kin::JointVector& v_max, bool& ee_bounded);
  /// q += h q_dot_, clamped to the position limits; true when a joint was clamped.
  bool integrate(double h, kin::JointVector& q);
  // q_dot of the selected law for the first `rows` rows of jacobian_e_ / weighted error_e_.
  void solveRate(int rows, kin::JointVector& q_dot);
  // Evaluates the enabled constraints at the current data_ (and q) into rows_.
  void evaluateConstraints(const kin::JointVector& q);
  // Applies the activation rule (master_ik_params.hpp) given the unconstrained q_dot.
  void updateActivation(const kin::JointVector& q_dot_task, int& blocked);
  // Blend activation: picks the row with the largest smooth weight; returns that weight.
  double updateBlend();
  // Smallest singular value of [J; row of the first enabled constraint] (see MasterIkResult).
  double extendedMinSingularValue();
  double gainOf(MasterConstraint constraint) const;
  // Largest |e_c| fed to the row (correction_limit in the row's error units), 0: none.
  double errorCapOf(MasterConstraint constraint) const;
  ConstraintRow& rowOf(MasterConstraint constraint);
  bool enabled(MasterConstraint constraint) const;

  kin::ChainModel model_;
  MasterIkParams params_;
  JointLimitConstraint joint_limit_;
  ObstacleConstraint obstacle_;
  JointVolumeConstraint joint_volume_;

  // Workspace, sized once.
  kin::ChainData data_;
  kin::Jacobian jacobian_;
  ExtendedJacobian jacobian_e_;
  ExtendedVector error_e_;      // K e_y
  ExtendedSquare gram_;         // J_e J_e^T + lambda^2 I
  Eigen::LDLT<ExtendedSquare> gram_ldlt_;
  Eigen::Matrix<double, 6, 6> jjt_;                                  ///< J J^T, for the conditioning
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> conditioning_{6};
  ExtendedJacobian extended_probe_;                                  ///< [J; scaled row]
  ExtendedSquare extended_gram_;
  Eigen::SelfAdjointEigenSolver<ExtendedSquare> extended_conditioning_{7};
  kin::JointVector q_dot_task_, q_dot_, q_next_;
  ConstraintRow joint_limit_row_, obstacle_row_, joint_volume_row_;

  MasterConstraint active_ = MasterConstraint::kNone;
  bool has_reset_ = false;
};

}  // namespace teleop::ik
