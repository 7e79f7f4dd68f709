#pragma once
#include <optional>
#include <string_view>

#include "teleop/ik/param_range.hpp"
#include "teleop/words/enum_words.hpp"

namespace teleop::ik {

/// Which update rule SlaveIk iterates (section 4.2 of the seed, plus one singularity-robust rule).
enum class SlaveIkMethod {
  kPseudoInverse,       ///< SVD pseudo-inverse with condition-number cut-off + error halving (4.2.1)
  kDampedLeastSquares,  ///< dq = J^T (J J^T + lambda^2 I)^-1 e (eq 4.11), constant damping
  kJacobianTranspose,   ///< dq = alpha J^T K e (eq 4.18), alpha chosen per step (Buss)
  kAdaptiveDamping,     ///< DLS with damping from the smallest singular value (Nakamura/Maciejewski)
};

/// Every method and its word in config files: the one table (toString, slaveIkMethodFromString and
/// the parameter table read it).
inline constexpr words::EnumWord<SlaveIkMethod> kSlaveIkMethodWords[] = {
    {SlaveIkMethod::kPseudoInverse, "pinv"},
    {SlaveIkMethod::kDampedLeastSquares, "dls"},
    {SlaveIkMethod::kJacobianTranspose, "transpose"},
    {SlaveIkMethod::kAdaptiveDamping, "adaptive_dls"},
};
/// Short name of a method ("pinv", "dls", "transpose", "adaptive_dls"), as used in config files.
inline const char* toString(SlaveIkMethod method) { return words::wordOf(method, kSlaveIkMethodWords); }
/// Inverse of toString(); std::nullopt for an unknown name. Set-up only.
std::optional<SlaveIkMethod> slaveIkMethodFromString(std::string_view name);

/// Parameters of the slave (square 6x6 Jacobian) IK. All solvers work on the weighted 6-D task
///   e_w = [p_d - p; w * rotvec(R_d R^T)],  J_w = diag(1, 1, 1, w, w, w) J,
/// base frame, with w = orientation_weight, so every task quantity (residual, tolerance, damping,
/// singular values) is in metres (linear rows: [m], [m/rad]; angular rows scaled by w [m/rad]).
/// Plain struct: fill it, call validate() once at set-up, then the loop trusts it. Each numeric
/// field's key, unit, range and meaning are declared once, in kSlaveIkFields below.
struct SlaveIkParams {
  SlaveIkMethod method = SlaveIkMethod::kDampedLeastSquares;

  /// w [m/rad]: 1 rad of orientation error weighs as much as w metres of position error.
  /// ASSUMPTION: the seed gives no weight; 0.5 m/rad is about a quarter of the Titan's 2 m reach,
  /// so a 1 mrad tilt counts like 0.5 mm at the EE.
  double orientation_weight = 0.5;
  /// Converged when |e_w| <= tolerance [m]. Also the allowable error e of the seed's halving
  /// step (4.2.1). ASSUMPTION: 0.1 mm, a fifth of the seed's 0.5 mm tracking result.
  double tolerance = 1e-4;
  /// Iterations (steps) per solve() call, >= 1. ASSUMPTION: 100 keeps one solve within a few
  /// hundred microseconds on a 6x6 problem, far below the 10 ms cycle.
  int max_iterations = 100;
  /// Largest change of any joint in one iteration [rad]; a larger step is scaled down as a
  /// whole (direction kept). ASSUMPTION: 0.1 rad keeps each step within the range where the
  /// linearisation J dq ~ dx holds for the Titan's ~2 m reach.
  double max_step_rad = 0.1;

  /// kPseudoInverse: singular values below sigma_max / condition_number_cutoff are dropped
  /// (the seed's "condition number" 25, 4.2.1). Must be > 1.
  double condition_number_cutoff = 25.0;
  /// kPseudoInverse: at most this many halvings of dx per iteration while
  /// e_p = |(I - J J^+) dx| > tolerance (4.2.1). ASSUMPTION: 20 halvings shrink dx by 1e6.
  int max_halvings = 20;

  /// kDampedLeastSquares: lambda [m] in eq 4.11. 3.5 is the seed's value (chapter 6.2); it damps
  /// every direction of the Titan's Jacobian (whose singular values are all below ~2.5 m), so it
  /// converges slowly; values around 0.05 m track far better.
  double damping = 3.5;

  /// kJacobianTranspose: multiplier (0, 1] on Buss's step length
  /// alpha = <e, J J^T e> / <J J^T e, J J^T e>, which minimises |e - alpha J J^T e| (the
  /// linearised error after the step), so the linearised error never grows. K = I on the
  /// weighted task (K = diag(1,1,1,w^2,w^2,w^2) on the unweighted one).
  double transpose_gain = 1.0;

  /// kAdaptiveDamping: damping switches on when sigma_min < singular_threshold [m]:
  /// lambda^2 = (1 - (sigma_min / eps)^2) lambda_max^2 (Nakamura/Maciejewski), else 0.
  /// ASSUMPTION: eps = 0.05 m, lambda_max = 0.05 m: with w = 0.5 the Titan's weighted sigma_min
  /// is 0.20 m in its initial pose, 0.033 m at q = 0 and 0 at the elbow singularity or with the
  /// wrist axes aligned (q5 = +-pi/2), so damping acts only close to a singularity.
  double singular_threshold = 0.05;
  double max_damping = 0.05;

  /// Throws std::invalid_argument naming the first field outside its range (kSlaveIkFields).
  /// Set-up only.
  void validate() const;
};

/// The numeric keys of SlaveIkParams (the `ik` section of a deployment's slave station, a
/// scenario's `slave_ik`), in the order the parameter table lists them after `method`.
inline constexpr NumericField<SlaveIkParams> kSlaveIkFields[] = {
    numberField(&SlaveIkParams::orientation_weight, "orientation_weight", "m/rad", {above(0), atMost(100)},
                "w: 1 rad of orientation error weighs as much as w metres of position error"),
    numberField(&SlaveIkParams::tolerance, "tolerance", "m", {atLeast(1e-12), atMost(1)},
                "converged when the weighted error is below this"),
    integerField(&SlaveIkParams::max_iterations, "max_iterations", {atLeast(1), atMost(100000)},
                 "iterations per solve (per cycle)"),
    // Up to 10 rad: a bound above every joint's range switches the clamp off.
    numberField(&SlaveIkParams::max_step_rad, "max_step_rad", "rad", {atLeast(1e-6), atMost(10)},
                "largest change of any joint in one iteration; a larger step is scaled down as a whole"),
    numberField(&SlaveIkParams::condition_number_cutoff, "condition_number_cutoff", "", {above(1), atMost(1e12)},
                "pinv: singular values below sigma_max / this are dropped (the seed's 25)"),
    integerField(&SlaveIkParams::max_halvings, "max_halvings", {atLeast(0), atMost(60)},
                 "pinv: halvings of dx per iteration"),
    numberField(&SlaveIkParams::damping, "damping", "m", {above(0), atMost(1e3)},
                "dls: lambda of eq 4.11 (the seed's 3.5)"),
    numberField(&SlaveIkParams::transpose_gain, "transpose_gain", "", {above(0), atMost(1)},
                "transpose: multiplier on Buss's step length"),
    numberField(&SlaveIkParams::singular_threshold, "singular_threshold", "m", {above(0), atMost(1e3)},
                "adaptive_dls: damping switches on below this smallest singular value"),
    numberField(&SlaveIkParams::max_damping, "max_damping", "m", {above(0), atMost(1e3)},
                "adaptive_dls: largest lambda"),
};

}  // namespace teleop::ik
