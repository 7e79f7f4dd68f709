#include "teleop/bilateral/ee_wrench.hpp"

#include <Eigen/Cholesky>

namespace teleop::bilateral {

bool wrenchFromJointEfforts(const kin::Jacobian& jacobian_base, const kin::JointVector& tau, EeWrench& wrench,
                            double lambda) {
  wrench = EeWrench{};
  if (tau.size() != jacobian_base.cols() || !tau.allFinite() || !jacobian_base.allFinite()) return false;
  Eigen::Matrix<double, 6, 6> normal = jacobian_base * jacobian_base.transpose();
  normal.diagonal().array() += lambda * lambda;
  const Eigen::Matrix<double, 6, 1> w = normal.ldlt().solve(jacobian_base * tau);
  if (!w.allFinite()) return false;
  wrench.force = w.head<3>();
  wrench.torque = w.tail<3>();
  return true;
}

void jointEffortsForForce(const kin::Jacobian& jacobian_base, const Eigen::Vector3d& f_base,
                          kin::JointVector& tau) {
  tau.resize(jacobian_base.cols());
  tau = jacobian_base.topRows<3>().transpose() * f_base;
}

}  // namespace teleop::bilateral
