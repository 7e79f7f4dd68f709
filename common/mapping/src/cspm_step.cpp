#include "teleop/mapping/cspm_step.hpp"

#include "teleop/kinematics/pose_error.hpp"

namespace teleop::mapping {

kin::Twist indexAndScale(const kin::Twist& master_base_motion, const MappingParams& params) {
  const Eigen::Matrix3d& slave_R_master = params.slave_base_R_master_base;
  kin::Twist slave_base_motion;
  // Indexing: a rotation vector transforms like a vector, rotvec(R A R^T) = R rotvec(A).
  slave_base_motion.head<3>() = params.scale_translation * (slave_R_master * master_base_motion.head<3>());
  slave_base_motion.tail<3>() = params.scale_rotation * (slave_R_master * master_base_motion.tail<3>());
  return slave_base_motion;  // eq 4.3
}

kin::Twist scaledTwist(const kin::Transform& master_base_T_ee_prev,
                       const kin::Transform& master_base_T_ee_next, double dt,
                       const MappingParams& params) {
  return indexAndScale(kin::twistBetween(master_base_T_ee_prev, master_base_T_ee_next, dt), params);
}

kin::Transform slaveTarget(const kin::Transform& slave_base_T_anchor,
                           const kin::Transform& master_base_T_anchor,
                           const kin::Transform& master_base_T_ee, const MappingParams& params) {
  const kin::Twist master_motion = kin::poseError(master_base_T_ee, master_base_T_anchor);
  return kin::applyDisplacement(slave_base_T_anchor, indexAndScale(master_motion, params));
}

}  // namespace teleop::mapping
