#include "teleop/kinematics/jacobian.hpp"

namespace teleop::kin {

void jacobianBase(const ChainModel& model, const ChainData& data, Jacobian& jacobian_base) {
  const int n = model.jointCount();
  jacobian_base.resize(6, n);
  const Eigen::Vector3d p_ee = data.base_T_ee().translation();
  for (int j = 0; j < n; ++j) {
    const Transform& base_T_axis = data.base_T_frame[static_cast<size_t>(model.axisFrameOfJoint(j))];
    const Eigen::Vector3d z = base_T_axis.linear().col(2);
    jacobian_base.block<3, 1>(0, j) = z.cross(p_ee - base_T_axis.translation());
    jacobian_base.block<3, 1>(3, j) = z;
  }
}

void pointJacobianBase(const ChainModel& model, const ChainData& data, int frame,
                       const Eigen::Vector3d& point_base, PointJacobian& jacobian_base) {
  const int n = model.jointCount();
  jacobian_base.resize(3, n);
  for (int j = 0; j < n; ++j) {
    const int axis_frame = model.axisFrameOfJoint(j);
    // Joint j's row leads to frame axis_frame + 1; rows after `frame` do not carry the point.
    if (axis_frame >= frame) {
      jacobian_base.col(j).setZero();
      continue;
    }
    const Transform& base_T_axis = data.base_T_frame[static_cast<size_t>(axis_frame)];
    const Eigen::Vector3d z = base_T_axis.linear().col(2);
    jacobian_base.col(j) = z.cross(point_base - base_T_axis.translation());
  }
}

}  // namespace teleop::kin
