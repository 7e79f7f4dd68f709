#include "teleop/station/message_conversions.hpp"

#include <cmath>

namespace teleop::station {

void toMessage(const kin::Transform& pose, msg::Pose& out) {
  const Eigen::Quaterniond q(pose.linear());
  out.position().x(pose.translation().x());
  out.position().y(pose.translation().y());
  out.position().z(pose.translation().z());
  out.orientation().w(q.w());
  out.orientation().x(q.x());
  out.orientation().y(q.y());
  out.orientation().z(q.z());
}

void toMessage(const Eigen::Vector3d& v, msg::Vector3& out) {
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
}

bool wrenchFromMessage(const msg::Wrench& in, Eigen::Vector3d& force, Eigen::Vector3d& torque) {
  const Eigen::Vector3d f(in.force().x(), in.force().y(), in.force().z());
  const Eigen::Vector3d m(in.torque().x(), in.torque().y(), in.torque().z());
  if (!f.allFinite() || !m.allFinite()) return false;
  force = f;
  torque = m;
  return true;
}

bool fromMessage(const msg::Pose& in, kin::Transform& out) {
  const Eigen::Vector3d p(in.position().x(), in.position().y(), in.position().z());
  const Eigen::Quaterniond q(in.orientation().w(), in.orientation().x(), in.orientation().y(),
                             in.orientation().z());
  if (!p.allFinite() || !q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-6) return false;
  out.setIdentity();
  out.translation() = p;
  out.linear() = q.normalized().toRotationMatrix();
  return true;
}

void toMessage(const kin::JointVector& q, const kin::JointVector* qdot, msg::JointState& out) {
  const auto n = static_cast<size_t>(q.size());
  out.position().resize(n);
  for (size_t j = 0; j < n; ++j) out.position()[j] = q[static_cast<Eigen::Index>(j)];
  if (qdot != nullptr && qdot->size() == q.size()) {
    out.velocity().resize(n);
    for (size_t j = 0; j < n; ++j) out.velocity()[j] = (*qdot)[static_cast<Eigen::Index>(j)];
  } else {
    out.velocity().clear();
  }
}

bool jointsFromMessage(const msg::JointState& in, int joint_count, kin::JointVector& out) {
  const std::vector<double>& position = in.position();
  if (joint_count > kin::kMaxJoints || static_cast<int>(position.size()) != joint_count) return false;
  for (double value : position) {
    if (!std::isfinite(value)) return false;
  }
  out.resize(joint_count);
  for (int j = 0; j < joint_count; ++j) out[j] = position[static_cast<size_t>(j)];
  return true;
}

bool commandFromMessage(const msg::CartesianCommand& in, kin::Transform& base_T_target, kin::Twist& twist) {
  kin::Transform pose;
  if (!fromMessage(in.base_T_target(), pose)) return false;
  kin::Twist t;
  for (int i = 0; i < 6; ++i) t[i] = in.twist()[static_cast<size_t>(i)];
  if (!t.allFinite()) return false;
  base_T_target = pose;
  twist = t;
  return true;
}

}  // namespace teleop::station
