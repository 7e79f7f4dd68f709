#pragma once
#include "teleop/kinematics/types.hpp"

namespace teleop::ik {

/// The master's redundancy-resolution constraints (sections 4.3.2-4.3.4).
enum class MasterConstraint {
  kNone,         ///< no row added: plain closed-loop IK (eq 4.18)
  kJointLimit,   ///< joint-limit avoidance (4.3.2)
  kObstacle,     ///< obstacle avoidance (4.3.3)
  kJointVolume,  ///< joint volume limitation constraint, JVLC (4.3.4)
};

/// "none", "joint_limit", "obstacle", "joint_volume".
const char* toString(MasterConstraint constraint);

/// One constraint evaluated at the current configuration: the row it adds to the extended
/// Jacobian J_e (eq 4.32), its entry of the extended error e_y (eq 4.33), and where the
/// configuration stands relative to the constraint's threshold.
struct ConstraintRow {
  /// Row of J_e, stored as an N-vector (u_i^T of eq 4.24 or J_do^T of eq 4.28).
  kin::JointVector row;
  /// Entry of e_y (e_q of eq 4.22 [rad] or e_o of eq 4.26 [m^2]); 0 on the threshold.
  double error = 0.0;
  /// Signed margin to the threshold: > 0 on the allowed side, 0 on the threshold [rad or m].
  double margin = 0.0;
  /// +1 or -1: the margin's rate has the sign of margin_sign * row . q_dot.
  double margin_sign = 1.0;
  /// Distance reported to the user: d_q [rad] (joint to its limit), |d_o| [m] (point to the
  /// sphere's centre).
  double distance = 0.0;
  /// Positive factor that the DLS law applies to both the row and its error before solving, so
  /// the row is commensurate with the EE rows: 1/|d_o| for the spheres (the row becomes the
  /// unit direction times J_po [m/rad], the error ~ d_hat - |d_o| [m]), 1 for a joint.
  double dls_scale = 1.0;
};

}  // namespace teleop::ik
