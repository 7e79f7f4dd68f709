#include "ros2_conversion.hpp"

#include <sstream>

#include "teleop/console/operator_console.hpp"

namespace teleop::ros2_mirror {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

void setHeader(std_msgs::msg::dds_::Header_& header, std::int64_t stamp_ns, const std::string& frame) {
  header.stamp(rosTime(stamp_ns));
  header.frame_id(frame);
}

geometry_msgs::msg::dds_::Quaternion_ rosQuaternion(double w, double x, double y, double z) {
  geometry_msgs::msg::dds_::Quaternion_ q;
  q.x(x);
  q.y(y);
  q.z(z);
  q.w(w);
  return q;
}

geometry_msgs::msg::dds_::Vector3_ rosVector(double x, double y, double z) {
  geometry_msgs::msg::dds_::Vector3_ v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

std::uint8_t levelOf(msg::StationState state) {
  switch (state) {
    case msg::STATION_HOLDING:
      return 1;  // WARN
    case msg::STATION_ESTOPPED:
    case msg::STATION_FAULT:
      return 2;  // ERROR
    default:
      return 0;  // OK
  }
}

template <class T>
std::string text(const T& value) {
  std::ostringstream out;
  out << value;  // as the recorder writes status.csv
  return out.str();
}

}  // namespace

ros_msg::Time rosTime(std::int64_t unix_ns) {
  std::int64_t sec = unix_ns / kNsPerS;
  std::int64_t nsec = unix_ns % kNsPerS;
  if (nsec < 0) {
    nsec += kNsPerS;
    --sec;
  }
  ros_msg::Time t;
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(nsec));
  return t;
}

std::int64_t sampleTimeNs(const msg::JointState& sample, bool slave) {
  return slave ? sample.publish_time_ns() : sample.source_time_ns();
}

void toJointState(const msg::JointState& in, std::int64_t stamp_ns, const std::vector<std::string>& names,
                  ros_msg::JointState& out) {
  setHeader(out.header(), stamp_ns, "");
  out.name(names);
  out.position().assign(in.position().begin(), in.position().end());
  // ROS: velocity empty or one per joint.
  if (in.velocity().size() == in.position().size()) {
    out.velocity().assign(in.velocity().begin(), in.velocity().end());
  } else {
    out.velocity().clear();
  }
  out.effort().clear();
}

void toPoseStamped(const Eigen::Isometry3d& frame_T_pose, std::int64_t stamp_ns, const std::string& frame,
                   ros_msg::PoseStamped& out) {
  setHeader(out.header(), stamp_ns, frame);
  const Eigen::Vector3d p = frame_T_pose.translation();
  const Eigen::Quaterniond q(frame_T_pose.rotation());
  out.pose().position().x(p.x());
  out.pose().position().y(p.y());
  out.pose().position().z(p.z());
  out.pose().orientation(rosQuaternion(q.w(), q.x(), q.y(), q.z()));
}

void toTargetPose(const msg::CartesianCommand& in, const std::string& frame, ros_msg::PoseStamped& out) {
  setHeader(out.header(), in.publish_time_ns(), frame);
  const msg::Pose& pose = in.base_T_target();
  out.pose().position().x(pose.position().x());
  out.pose().position().y(pose.position().y());
  out.pose().position().z(pose.position().z());
  const msg::Quaternion& q = pose.orientation();  // (w, x, y, z)
  out.pose().orientation(rosQuaternion(q.w(), q.x(), q.y(), q.z()));
}

void toTargetTwist(const msg::CartesianCommand& in, const std::string& frame, ros_msg::TwistStamped& out) {
  setHeader(out.header(), in.publish_time_ns(), frame);
  const auto& v = in.twist();
  out.twist().linear(rosVector(v[0], v[1], v[2]));
  out.twist().angular(rosVector(v[3], v[4], v[5]));
}

void toWrenchStamped(const msg::Wrench& in, const std::string& frame, ros_msg::WrenchStamped& out) {
  setHeader(out.header(), in.measured_time_ns(), frame);
  out.wrench().force(rosVector(in.force().x(), in.force().y(), in.force().z()));
  out.wrench().torque(rosVector(in.torque().x(), in.torque().y(), in.torque().z()));
}

void toDiagnosticStatus(const msg::StationStatus& in, ros_msg::DiagnosticStatus& out) {
  const std::string station = in.station_name().to_string();
  const std::string state = console::toString(in.state());
  const std::string message = in.message().to_string();
  out.level(levelOf(in.state()));
  out.name("teleop/" + station);
  out.message(message.empty() ? state : state + ": " + message);
  out.hardware_id(station);
  const std::pair<const char*, std::string> values[] = {
      {"hold_reason", in.hold_reason().to_string()},
      {"solver_status", console::toString(in.solver_status())},
      {"residual", text(in.residual())},
      {"tracking_error_m", text(in.tracking_error_m())},
      {"received", text(in.received_count())},
      {"rejected", text(in.rejected_count())},
      {"stale", text(in.stale_count())},
      {"future", text(in.future_count())},
      {"foreign_writer", text(in.foreign_writer_count())},
      {"unsafe", text(in.unsafe_count())},
      {"dropped", text(in.dropped_count())},
      {"estop_latched_ns", text(in.estop_latched_ns())},
      {"commands_refused", text(in.command_refused_count())},
      {"secured", in.secured() ? "1" : "0"},
  };
  out.values().resize(std::size(values));
  for (std::size_t i = 0; i < std::size(values); ++i) {
    out.values()[i].key(values[i].first);
    out.values()[i].value(values[i].second);
  }
}

ros_msg::TransformStamped toTransform(const Eigen::Isometry3d& parent_T_child, std::int64_t stamp_ns,
                                      const std::string& parent, const std::string& child) {
  ros_msg::TransformStamped t;
  setHeader(t.header(), stamp_ns, parent);
  t.child_frame_id(child);
  const Eigen::Vector3d p = parent_T_child.translation();
  const Eigen::Quaterniond q(parent_T_child.rotation());
  t.transform().translation(rosVector(p.x(), p.y(), p.z()));
  t.transform().rotation(rosQuaternion(q.w(), q.x(), q.y(), q.z()));
  return t;
}

void appendStaticTransforms(const urdf::UrdfTree& tree, std::int64_t stamp_ns, ros_msg::TFMessage& out) {
  for (const urdf::UrdfJoint& joint : tree.joints) {
    if (joint.revolute) continue;
    out.transforms().push_back(
        toTransform(urdf::parentTChild(joint, 0.0), stamp_ns, joint.parent, joint.child));
  }
}

bool toMovingTransforms(const urdf::UrdfTree& tree, const std::vector<double>& q, std::int64_t stamp_ns,
                        ros_msg::TFMessage& out) {
  std::size_t revolute = 0;
  for (const urdf::UrdfJoint& joint : tree.joints) revolute += joint.revolute ? 1 : 0;
  if (q.size() != revolute) return false;
  out.transforms().clear();
  for (const urdf::UrdfJoint& joint : tree.joints) {
    if (!joint.revolute) continue;
    out.transforms().push_back(
        toTransform(urdf::parentTChild(joint, q[static_cast<std::size_t>(joint.joint_index)]), stamp_ns,
                    joint.parent, joint.child));
  }
  return true;
}

}  // namespace teleop::ros2_mirror
