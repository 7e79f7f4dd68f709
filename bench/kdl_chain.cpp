#include "kdl_chain.hpp"

#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <stdexcept>
#include <string>

namespace teleop::bench {

KDL::Chain toKdlChain(const kin::ChainModel& model) {
  KDL::Chain chain;
  int next_joint = 0;
  for (const kin::DhRow& row : model.rows()) {
    const KDL::Frame tip = KDL::Frame::DH(row.a, row.alpha, row.d, row.theta_offset);
    if (row.isFixed()) {
      chain.addSegment(KDL::Segment(row.frame, KDL::Joint(KDL::Joint::None), tip));
      continue;
    }
    if (row.joint != next_joint)
      throw std::invalid_argument("toKdlChain: chain '" + model.name() + "' row '" + row.frame +
                                  "' drives joint " + std::to_string(row.joint) + ", expected " +
                                  std::to_string(next_joint) + " (KDL numbers joints in row order)");
    ++next_joint;
    chain.addSegment(KDL::Segment(row.frame, KDL::Joint(KDL::Joint::RotZ), tip));
  }
  return chain;
}

KDL::JntArray toKdl(const kin::JointVector& q) {
  KDL::JntArray out(static_cast<unsigned int>(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) out(static_cast<unsigned int>(i)) = q[i];
  return out;
}

KDL::Frame toKdl(const kin::Transform& a_T_b) {
  const Eigen::Matrix3d& r = a_T_b.linear();
  const Eigen::Vector3d& p = a_T_b.translation();
  return KDL::Frame(
      KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      KDL::Vector(p.x(), p.y(), p.z()));
}

kin::Transform fromKdl(const KDL::Frame& a_T_b) {
  kin::Transform out = kin::Transform::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.matrix()(i, j) = a_T_b.M(i, j);
    out.matrix()(i, 3) = a_T_b.p(i);
  }
  return out;
}

kin::JointVector fromKdl(const KDL::JntArray& q) {
  kin::JointVector out(static_cast<Eigen::Index>(q.rows()));
  for (unsigned int i = 0; i < q.rows(); ++i) out[i] = q(i);
  return out;
}

}  // namespace teleop::bench
