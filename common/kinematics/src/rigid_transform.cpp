#include "teleop/kinematics/rigid_transform.hpp"

namespace teleop::kin {

double orthonormalityError(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

bool isRotation(const Eigen::Matrix3d& r) {
  // Written so that a NaN anywhere fails every comparison and so the test.
  return r.allFinite() && orthonormalityError(r) <= kRotationTolerance && r.determinant() > 0.0;
}

bool isRigidTransform(const Transform& t) { return t.matrix().topRows<3>().allFinite() && isRotation(t.linear()); }

}  // namespace teleop::kin
