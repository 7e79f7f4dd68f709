#pragma once
#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "teleop/ik/param_range.hpp"
#include "teleop/words/enum_words.hpp"

namespace teleop::ik {

/// Update law of the master's closed-loop IK (section 4.3 of the seed).
enum class MasterIkLaw {
  /// q_dot = alpha J_e^T K e_y (eqs 4.18, 4.31): the seed's law, used to reproduce chapter 6.
  kJacobianTranspose,
  /// q_dot = alpha J_e^T (J_e J_e^T + lambda^2 I)^-1 K e_y: the damped least-squares inverse
  /// (eq 4.11) of the same extended Jacobian; tracks far better than the transpose.
  kDampedLeastSquares,
};

/// Every law and its word in config files: the one table.
inline constexpr words::EnumWord<MasterIkLaw> kMasterIkLawWords[] = {
    {MasterIkLaw::kJacobianTranspose, "transpose"},
    {MasterIkLaw::kDampedLeastSquares, "dls"},
};
/// Short name of a law ("transpose", "dls"), as used in config files.
inline const char* toString(MasterIkLaw law) { return words::wordOf(law, kMasterIkLawWords); }
/// Inverse of toString(); std::nullopt for an unknown name. Set-up only.
std::optional<MasterIkLaw> masterIkLawFromString(std::string_view name);

/// How a constraint row enters the extended Jacobian (chapter 4.3.5: "a proper criterion to
/// activate and deactivate the constraints").
enum class ConstraintActivation {
  /// The seed's rule: the row is switched in (weight 1) when the threshold is crossed and out by
  /// the release rule below. Used for the chapter 6 reproduction runs.
  kSwitch,
  /// Beyond the seed: the row's weight w rises smoothly (3s^2 - 2s^3) from 0 to 1 as the margin
  /// goes from blend_width to 0, and the error fed to it is only the violation past the
  /// threshold; nothing switches, so the DLS solution changes continuously as well.
  kBlend,
};

inline constexpr words::EnumWord<ConstraintActivation> kConstraintActivationWords[] = {
    {ConstraintActivation::kSwitch, "switch"},
    {ConstraintActivation::kBlend, "blend"},
};
/// "switch" / "blend".
inline const char* toString(ConstraintActivation activation) {
  return words::wordOf(activation, kConstraintActivationWords);
}
std::optional<ConstraintActivation> constraintActivationFromString(std::string_view name);

/// Which limit of the constrained joint the joint-limit avoidance guards (sign of u_i, eq 4.24).
enum class JointLimitSide {
  kLower,  ///< d_q = q_i - limit, row +u_i^T
  kUpper,  ///< d_q = limit - q_i, row -u_i^T
};

inline constexpr words::EnumWord<JointLimitSide> kJointLimitSideWords[] = {
    {JointLimitSide::kLower, "lower"},
    {JointLimitSide::kUpper, "upper"},
};
/// "lower" / "upper".
inline const char* toString(JointLimitSide side) { return words::wordOf(side, kJointLimitSideWords); }

// Activation rule shared by the three constraints. Each constraint has a signed margin m
// (positive on the allowed side, 0 on its threshold) and an error e_c that is 0 where m = 0:
//   inactive -> active  when m <= activation_margin   (activation_margin <= 0)
//   active -> inactive  when m >= release_margin, or when m >= 0 and the unconstrained step
//                       (EE task alone) would increase m (the task pulls away by itself).
// Activating exactly at the threshold means e_c = 0 at the switch, so the transpose law's joint
// velocity is continuous there (chapter 4.3.5: a constraint switched in late blows up the error).

inline constexpr double kPi = 3.14159265358979323846;

/// The activation-rule fields every constraint S has (activation_margin, release_margin, gain,
/// correction_limit, blend_width), for margins up to `span`: in m with keys of the same name
/// (the two sphere constraints), or in radians with keys in degrees (`_deg`, the joint limit).
template <class S>
constexpr std::array<NumericField<S>, 5> activationRuleFields(double span, bool degrees) {
  const auto margin = [degrees](double S::*member, const char* metres_key, const char* degrees_key, ParamRange range,
                          const char* description) {
    return degrees ? degreesField<S>(member, degrees_key, range, description)
                   : numberField<S>(member, metres_key, "m", range, description);
  };
  return {margin(&S::activation_margin, "activation_margin", "activation_margin_deg", {atLeast(-span), atMost(0)},
                 "margin at which the row switches in (<= 0)"),
          margin(&S::release_margin, "release_margin", "release_margin_deg", {atLeast(0), atMost(span)},
                 "margin above which the row is always released"),
          numberField<S>(&S::gain, "gain", "", {above(0), atMost(1e9)}, "K entry of the added row"),
          margin(&S::correction_limit, "correction_limit", "correction_limit_deg", {atLeast(0), atMost(span)},
                 "largest violation fed to the row; 0: no clamp"),
          margin(&S::blend_width, "blend_width", "blend_width_deg", {above(0), atMost(span)},
                 "activation blend: margin over which the row's weight rises")};
}

/// Joint-limit avoidance (section 4.3.2, eqs 4.22-4.24, chapter 6.1.1). Its keys:
/// kJointLimitFields below.
struct JointLimitConstraintParams {
  bool enabled = false;
  /// Constrained joint, 0-based (1 = q2, the shoulder pitch, as the seed chooses).
  int joint_index = 1;
  /// Which limit is guarded. The chapter 6.1.1 trajectories drive the shoulder pitch negative.
  JointLimitSide side = JointLimitSide::kLower;
  /// The limit q_i,min or q_i,max [rad]. Seed (6.1.1): the shoulder pitch must not pass -30 deg.
  double limit = -30.0 * kPi / 180.0;
  /// d_hat_q [rad] (eq 4.22): allowed approach to the limit; the constraint holds d_q = d_hat_q,
  /// i.e. the joint at limit + d_hat_q (lower side). ASSUMPTION: 0, the seed locks the joint at
  /// the -30 deg limit itself ("maintains the joint at that threshold value").
  double threshold = 0.0;
  /// Margin m = d_q - d_hat_q [rad] at which the row switches in (<= 0). ASSUMPTION: 0.
  double activation_margin = 0.0;
  /// Margin [rad] above which the row is always released (>= 0). ASSUMPTION: 0.5 deg.
  double release_margin = 0.5 * kPi / 180.0;
  /// K entry of the added row [1/s per alpha], applied to e_q [rad].
  /// ASSUMPTION: 1500; alpha k h stays below 2 (stable) with 1 ms sub-steps, and the overshoot
  /// past the threshold is a fraction of a degree.
  double gain = 1500.0;
  /// Largest violation [rad] fed to the row: the error e_q is clamped to +-correction_limit, so a
  /// start past the threshold is corrected at a bounded rate instead of in one jump. 0: no clamp.
  double correction_limit = 0.0;
  /// Margin [rad] over which the row's weight blends in (activation: blend only).
  double blend_width = 2.0 * kPi / 180.0;

  void validate() const;
};

/// The numeric keys of the joint limit (a constraints file's joint_limit section), in the order
/// the parameter table lists them after `enabled` and `side`; the margins in degrees.
inline constexpr auto kJointLimitFields = joinFields(
    std::array{
        integerField(&JointLimitConstraintParams::joint_index, "joint_index", {atLeast(0), atMost(11)},
                     "constrained joint, 0-based (1 = q2)"),
        degreesField(&JointLimitConstraintParams::limit, "limit_deg", {atLeast(-4.0 * kPi), atMost(4.0 * kPi)},
                     "the limit (the seed's -30 deg)"),
        degreesField(&JointLimitConstraintParams::threshold, "threshold_deg", {atLeast(0), atMost(2.0 * kPi)},
                     "d_hat_q (eq 4.22): the joint is held at limit + threshold"),
    },
    activationRuleFields<JointLimitConstraintParams>(2.0 * kPi, true));

/// The activation rule of the two sphere constraints (obstacle, JVLC), margins in m.
/// ASSUMPTIONS (both spheres are of similar size): switch in at the threshold, release after
/// 5 mm, K 1e5 on e_o [m^2], no clamp, 10 mm blend.
struct SphereRuleParams {
  /// Margin [m] at which the row switches in (<= 0): m = |d_o| - d_hat_o for the obstacle,
  /// d_hat_o - |d_o| for the JVLC.
  double activation_margin = 0.0;
  /// Margin [m] above which the row is always released (>= 0).
  double release_margin = 0.005;
  /// K entry of the added row, applied to e_o [m^2]. The row's norm is about
  /// d_hat |J_po| ~ 0.1 m^2/rad, so alpha k |row|^2 h ~ 1 at 1 ms sub-steps (stable), and the row
  /// outweighs the EE rows where the two conflict.
  double gain = 1.0e5;
  /// Largest violation [m] fed to the row: e_o is clamped to +-radius * correction_limit
  /// (e_o ~ radius * (violation) near the threshold), so a start inside the sphere is left at
  /// a bounded rate. 0: no clamp (default: a clamped row is a saturated spring that an EE task
  /// pulling hard enough overcomes; max_ee_speed already bounds the jolt of a start inside).
  double correction_limit = 0.0;
  /// Margin [m] over which the row's weight blends in (activation: blend only).
  double blend_width = 0.01;
};

/// Obstacle avoidance by one point on the upper arm (section 4.3.3, eqs 4.25-4.28, ch 6.1.2).
/// Its keys: kObstacleFields below.
struct ObstacleConstraintParams : SphereRuleParams {
  bool enabled = false;
  /// c: centre of the spherical obstacle in the WAM base frame [m].
  /// ASSUMPTION: the seed puts it at the armrest without coordinates; placed by the chapter 6
  /// search (tools/ch6_start_search.py); see config/master/wam_constraints.yaml.
  Eigen::Vector3d centre_base{0.2682, 0.0957, 0.3663};
  /// d_hat_o [m]: the sphere's radius, 8 in (chapter 6.1.2).
  double radius = 0.2032;
  /// Frame whose origin, with the base origin (the J1-J3 intersection), defines the upper-arm
  /// line: 3 = origin of frame 3 of Table 3.1, joint four's centre.
  int line_frame = 3;
  /// Distance [m] of the avoiding point from the base origin along that line: 0.45 (ch 6.1.2).
  double point_distance = 0.45;

  void validate() const;
};

/// The numeric keys of the obstacle section, in the table's order after `enabled` and `centre_base`.
inline constexpr auto kObstacleFields = joinFields(
    std::array{
        numberField(&ObstacleConstraintParams::radius, "radius", "m", {above(0), atMost(10)},
                    "d_hat_o: the sphere's radius (8 in)"),
        integerField(&ObstacleConstraintParams::line_frame, "line_frame", {atLeast(1), atMost(24)},
                     "frame whose origin, with the base's, defines the upper-arm line"),
        numberField(&ObstacleConstraintParams::point_distance, "point_distance", "m", {atLeast(0), atMost(10)},
                    "avoiding point's distance along that line"),
    },
    activationRuleFields<ObstacleConstraintParams>(10.0, false));

/// Joint volume limitation constraint, JVLC (section 4.3.4, chapter 6.1.3): joint four's centre
/// stays within `radius` of where it was at MasterIk::reset(). Its keys: kJointVolumeFields below.
struct JointVolumeConstraintParams : SphereRuleParams {
  bool enabled = false;
  /// Frame whose origin is kept inside the sphere: 3 = joint four's centre (Table 3.1).
  int frame = 3;
  /// d_hat_o [m]: 6 in (chapter 6.1.3).
  double radius = 0.1524;

  void validate() const;
};

/// The numeric keys of the joint_volume section, in the table's order after `enabled`.
inline constexpr auto kJointVolumeFields = joinFields(
    std::array{
        integerField(&JointVolumeConstraintParams::frame, "frame", {atLeast(1), atMost(24)},
                     "frame whose origin stays inside the sphere (3: joint four)"),
        numberField(&JointVolumeConstraintParams::radius, "radius", "m", {above(0), atMost(10)}, "d_hat_o (6 in)"),
    },
    activationRuleFields<JointVolumeConstraintParams>(10.0, false));

/// Parameters of MasterIk. Plain struct: fill it, validate() once at set-up (the MasterIk
/// constructor does), then the loop trusts it. Field names are the keys of
/// config/master/wam_constraints.yaml.
struct MasterIkParams {
  // The key, unit, range and meaning of each top-level number: kMasterIkFields below.
  MasterIkLaw law = MasterIkLaw::kJacobianTranspose;
  /// alpha in eq 4.31 (scalar in front of J_e^T K e_y). ASSUMPTION: 1, the gains live in K.
  double alpha = 1.0;
  /// K entries for the three position rows [1/s per m^2 of Jacobian, transpose law; 1/s, DLS].
  /// ASSUMPTION (see docs/ik_master.md): chosen with substeps so alpha K h stays in the stable
  /// range of the explicit integration (h = dt / substeps).
  double position_gain = 300.0;
  /// K entries for the three orientation rows, applied to the rotation-vector error [rad].
  double orientation_gain = 60.0;
  /// Integration sub-steps per step() call (>= 1); each re-evaluates FK, J_e and e_y.
  /// ASSUMPTION: 10, i.e. 1 ms sub-steps at the seed's 10 ms cycle.
  int substeps = 10;
  /// lambda [m] of the DLS law. ASSUMPTION: 0.05 m, well below the WAM's working singular
  /// values, so it only acts near singular (or algorithmically singular) configurations.
  double damping = 0.05;
  /// DLS law only: weight w_c multiplying the active constraint's row and error (after the row's
  /// dls_scale), so its residual costs w_c^2 times an EE residual of the same size. Where the
  /// task and the constraint conflict (J_e near-singular), the damped solution then gives way on
  /// the EE rather than on the constraint. ASSUMPTION: 10.
  double constraint_weight = 10.0;
  /// Joint velocities are scaled down as a whole (direction kept) so none exceeds this fraction
  /// of the model's velocity limit; the step then reports kDegraded. In (0, 1].
  double velocity_limit_scale = 1.0;
  /// Bound on the EE's linear speed [m/s] in every sub-step: q_dot is scaled down as a whole
  /// (direction kept) when |J_v q_dot| exceeds it, so one cycle never moves the EE more than
  /// max_ee_speed * dt (no jolt at a constraint's activation or at a start past a threshold).
  /// 0: no bound. The step then reports kDegraded. ASSUMPTION: 0.15 m/s, 3x the seed's fastest
  /// trajectory (5 cm/s): 1.5 mm per 10 ms cycle.
  double max_ee_speed = 0.15;
  /// How constraint rows are switched in (kSwitch: the seed's; kBlend: smooth weight).
  ConstraintActivation activation = ConstraintActivation::kSwitch;
  /// The step reports kConverged when the EE errors after it are within these [m], [rad].
  double position_tolerance = 1e-3;
  double orientation_tolerance = 1e-2;

  JointLimitConstraintParams joint_limit;
  ObstacleConstraintParams obstacle;
  JointVolumeConstraintParams joint_volume;

  /// Throws std::invalid_argument naming the first invalid field (e.g. "obstacle.radius").
  void validate() const;
};

/// The top-level numeric keys of MasterIkParams (a constraints file, config/master/), in the order
/// the parameter table lists them after `law` and `activation`.
inline constexpr NumericField<MasterIkParams> kMasterIkFields[] = {
    numberField(&MasterIkParams::alpha, "alpha", "", {above(0), atMost(1e6)}, "alpha of eq 4.31"),
    numberField(&MasterIkParams::position_gain, "position_gain", "1/s", {above(0), atMost(1e9)},
                "K entries of the 3 position rows"),
    numberField(&MasterIkParams::orientation_gain, "orientation_gain", "1/s", {above(0), atMost(1e9)},
                "K entries of the 3 orientation rows"),
    integerField(&MasterIkParams::substeps, "substeps", {atLeast(1), atMost(1000)},
                 "integration sub-steps per cycle"),
    numberField(&MasterIkParams::damping, "damping", "m", {above(0), atMost(1e3)}, "lambda of the dls law"),
    numberField(&MasterIkParams::constraint_weight, "constraint_weight", "", {above(0), atMost(1e6)},
                "dls law: weight of the active constraint row"),
    numberField(&MasterIkParams::velocity_limit_scale, "velocity_limit_scale", "", {above(0), atMost(1)},
                "joint speeds capped at this fraction of the robot's velocity limits"),
    numberField(&MasterIkParams::max_ee_speed, "max_ee_speed", "m/s", {atLeast(0), atMost(100)},
                "EE speed bound in every sub-step; 0: none"),
    numberField(&MasterIkParams::position_tolerance, "position_tolerance", "m", {above(0), atMost(1)},
                "converged below this EE position error"),
    numberField(&MasterIkParams::orientation_tolerance, "orientation_tolerance", "rad", {above(0), atMost(3.2)},
                "converged below this EE orientation error"),
};

}  // namespace teleop::ik
