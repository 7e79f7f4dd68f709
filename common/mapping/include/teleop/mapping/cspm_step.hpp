#pragma once
// The CSPM step as pure functions: master EE motion -> scaled, indexed slave EE motion.
// All functions are real-time safe (no allocation, no exceptions). `params` must have passed
// validateMappingParams().

#include "teleop/kinematics/types.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::mapping {

/// Rotates a twist or small displacement given in the master base frame into the slave base
/// frame (both the linear and the angular part) and applies C = diag(c_t I3, c_r I3) (eq 4.3).
kin::Twist indexAndScale(const kin::Twist& master_base_motion, const MappingParams& params);

/// Master EE twist between two samples (eq 4.2, rotation taken on SO(3)), scaled and indexed
/// (eq 4.3): slave EE twist in the slave base frame [m/s, rad/s]. dt [s] must be > 0.
kin::Twist scaledTwist(const kin::Transform& master_base_T_ee_prev,
                       const kin::Transform& master_base_T_ee_next, double dt,
                       const MappingParams& params);

/// Slave EE target in the slave base frame: the slave anchor displaced by
/// indexAndScale(poseError(master_now, master_anchor)). Position: p_s = p_sa + c_t R (p_m - p_ma).
/// Orientation: R_s = exp(c_r R phi) R_sa, with phi the rotation vector of R_m R_ma^T (master
/// base frame) and R the index rotation. With c_r != 1 the master rotation since the anchor must
/// stay below pi: phi is the shortest rotation, so it flips direction beyond pi.
kin::Transform slaveTarget(const kin::Transform& slave_base_T_anchor,
                           const kin::Transform& master_base_T_anchor,
                           const kin::Transform& master_base_T_ee, const MappingParams& params);

}  // namespace teleop::mapping
