#include "teleop/kinematics/forward_kinematics.hpp"

#include <cassert>
#include <cmath>

namespace teleop::kin {

ChainData::ChainData(const ChainModel& model) : frame_count(model.frameCount()) {
  for (auto& t : base_T_frame) t.setIdentity();
}

namespace {

// eq 3.1 with cos and sin of alpha given.
Transform dhTransform(double a, double ca, double sa, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  Transform t;
  // eq 3.1
  t.matrix() << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,            //
      0.0, sa, ca, d,                           //
      0.0, 0.0, 0.0, 1.0;
  return t;
}

/// base_T_next = base_T_prev * A (eq 3.1), expanded: A's rotation columns are [ct, st, 0],
/// [-st ca, ct ca, sa], [st sa, -ct sa, ca] and its origin a [ct, st, 0] + d [0, 0, 1], so the
/// next frame only combines the previous frame's columns (about half the work of a 4x4 product).
/// Leaves base_T_next's last row as it is ([0 0 0 1]).
void composeDh(const Transform& base_T_prev, double a, double ca, double sa, double d, double theta,
               Transform& base_T_next) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const auto r = base_T_prev.linear();
  const Eigen::Vector3d x = ct * r.col(0) + st * r.col(1);
  const Eigen::Vector3d y = ct * r.col(1) - st * r.col(0);
  const Eigen::Vector3d z = r.col(2);
  Eigen::Matrix4d& next = base_T_next.matrix();
  next.block<3, 1>(0, 0) = x;
  next.block<3, 1>(0, 1) = ca * y + sa * z;
  next.block<3, 1>(0, 2) = ca * z - sa * y;
  next.block<3, 1>(0, 3) = base_T_prev.translation() + a * x + d * z;
}

}  // namespace

Transform dhTransform(double a, double alpha, double d, double theta) {
  return dhTransform(a, std::cos(alpha), std::sin(alpha), d, theta);
}

void forwardKinematics(const ChainModel& model, const JointVector& q, ChainData& data) {
  assert(q.size() == model.jointCount());
  data.frame_count = model.frameCount();
  data.base_T_frame[0].setIdentity();
  for (int k = 0; k < model.rowCount(); ++k) {
    const DhRow& row = model.row(k);
    const auto frame = static_cast<size_t>(k);
    if (row.isFixed()) {
      data.base_T_frame[frame + 1] = data.base_T_frame[frame] * model.fixedTransform(k);
    } else {
      composeDh(data.base_T_frame[frame], row.a, model.cosAlpha(k), model.sinAlpha(k), row.d,
                row.theta_offset + q[row.joint], data.base_T_frame[frame + 1]);
    }
  }
}

Eigen::Vector3d pointInBase(const ChainData& data, int frame, const Eigen::Vector3d& point_in_frame) {
  return data.base_T_frame[static_cast<size_t>(frame)] * point_in_frame;
}

}  // namespace teleop::kin
