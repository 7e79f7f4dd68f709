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
      data.base_T_frame[frame + 1] =
          data.base_T_frame[frame] *
          dhTransform(row.a, model.cosAlpha(k), model.sinAlpha(k), row.d, row.theta_offset + q[row.joint]);
    }
  }
}

Eigen::Vector3d pointInBase(const ChainData& data, int frame, const Eigen::Vector3d& point_in_frame) {
  return data.base_T_frame[static_cast<size_t>(frame)] * point_in_frame;
}

}  // namespace teleop::kin
