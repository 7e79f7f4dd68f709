#pragma once
#include <Eigen/Core>

#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/ik/solve_result.hpp"
#include "teleop/ik/task_ldlt.hpp"
#include "teleop/ik/weighted_task.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::ik {

/// Position IK to tolerance for one-off solves (teleop-kin, benchmarks): not a rule of the seed and
/// not used by the stations or the chapter 6 scenarios, which track with SlaveIk. It is
/// Levenberg-Marquardt on the same weighted task as SlaveIk (e_w, J_w, |e_w| <= tolerance): the
/// damped step of eq 4.11, dq = J_w^T (J_w J_w^T + mu I)^-1 e_w, but mu adapts to each trial
/// (a step that lowers |e_w| is kept and mu shrinks; one that does not is undone and mu grows), so
/// it takes Gauss-Newton steps where the linearisation holds and short gradient-like steps where it
/// does not. Constant damping (SlaveIk dls) keeps one lambda everywhere and stalls on the targets
/// where that lambda is too small (steps overshoot and the error cycles) or too large (slow
/// creep); see docs/benchmarks.md. No step clamp: mu alone bounds the step (a 0.1 rad clamp cost
/// 0.5% of the Titan benchmark problems). q stays within the position limits (each trial is
/// clamped).
///
/// Uses SlaveIkParams' orientation_weight, tolerance and max_iterations (trials); the other
/// fields are the tracking rules' and are ignored. One object per thread.
class PositionIk {
 public:
  /// Throws std::invalid_argument as SlaveIk does. Set-up only (allocates).
  PositionIk(const kin::ChainModel& model, const SlaveIkParams& params);

  /// Moves q (in/out, [rad], seed on entry) toward base_T_target. Real-time safe: no allocation,
  /// no exceptions. Rejects input as SlaveIk::solve does. min_singular_value is that of J_w at
  /// the seed. Status: kConverged, else kAtJointLimit if the last kept step was clamped, else
  /// kNotConverged.
  SolveResult solve(const kin::Transform& base_T_target, kin::JointVector& q);

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  SlaveIkParams params_;
  WeightedTask task_;  ///< e_w, J_w, J_w J_w^T and the limits, as SlaveIk's
  TaskLdlt ldlt_;
  Vector6d error_w_, trial_error_w_;
  kin::JointVector step_, trial_q_;
};

}  // namespace teleop::ik
