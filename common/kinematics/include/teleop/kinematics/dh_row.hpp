#pragma once
#include <string>

namespace teleop::kin {

/// One row of a standard Denavit-Hartenberg table (eq 3.1):
/// prev_T_this = Rot_z(theta) * Trans_z(d) * Trans_x(a) * Rot_x(alpha),
/// with theta = q[joint] + theta_offset for a joint row, theta = theta_offset for a fixed row.
struct DhRow {
  std::string frame;        ///< name of the frame this row leads to, e.g. "1'" or "EE"
  double a = 0.0;           ///< [m]
  double alpha = 0.0;       ///< [rad]
  double d = 0.0;           ///< [m]
  double theta_offset = 0;  ///< [rad], e.g. -pi/2 for the WAM's theta4 - pi/2
  int joint = -1;           ///< index 0..N-1 of the joint variable, -1 for a fixed frame

  bool isFixed() const { return joint < 0; }
};

}  // namespace teleop::kin
