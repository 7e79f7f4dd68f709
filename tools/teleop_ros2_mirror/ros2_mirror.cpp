#include "ros2_mirror.hpp"

#include <algorithm>
#include <stdexcept>

#include "ros2_msgs/Ros2StandardMessagesPubSubTypes.h"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/transport/topics.hpp"
#include "urdf_writer.hpp"

namespace teleop::ros2_mirror {
namespace {

namespace dds = eprosima::fastdds::dds;

// Latest value only: the mirror republishes the newest sample at its own, lower rate.
template <class T>
transport::TopicSpec<T> latestOnly(transport::TopicSpec<T> spec, std::size_t depth) {
  spec.mailbox_depth = depth;
  return spec;
}

constexpr std::size_t kStatusSlots = 32;  // a Status per station between ticks, and room

}  // namespace

std::string rosTopic(const std::string& ros_namespace, const std::string& name) {
  return ros_namespace.empty() ? "rt/" + name : "rt/" + ros_namespace + "/" + name;
}

Ros2Mirror::Ros2Mirror(transport::Participant& system, Ros2Domain& ros,
                       const config::DeploymentConfig& deployment, const config::RobotConfig& master,
                       const config::RobotConfig& slave)
    : settings_(deployment.ros2_mirror),
      slave_base_R_master_base_(deployment.mapper.mapping.slave_base_R_master_base),
      ros_(ros),
      master_{master,
              urdf::describeUrdf(master),
              kin::ChainData(master.model),
              kin::JointVector(),
              false,
              nullptr,
              nullptr,
              nullptr,
              &counts_.master_joint_states},
      slave_{slave,
             urdf::describeUrdf(slave),
             kin::ChainData(slave.model),
             kin::JointVector(),
             true,
             nullptr,
             nullptr,
             nullptr,
             &counts_.slave_joint_states},
      master_sub_(system, latestOnly(transport::topics::kMasterJointState, 1)),
      slave_sub_(system, latestOnly(transport::topics::kSlaveJointState, 1)),
      command_sub_(system, latestOnly(transport::topics::kSlaveCartesianCommand, 1)),
      status_sub_(system, latestOnly(transport::topics::kStatus, kStatusSlots)) {
  const std::string& ns = settings_.ros_namespace;
  auto writer = [&](auto type_tag, const std::string& topic, Ros2Durability durability) {
    using PubSubType = decltype(type_tag);
    topics_.push_back(topic);
    return ros_.createWriter<PubSubType>(topic, durability);
  };
  using namespace sensor_msgs::msg::dds_;
  using namespace geometry_msgs::msg::dds_;
  for (Arm* arm : {&master_, &slave_}) {
    const std::string side = arm->slave ? "slave" : "master";
    arm->joint_writer =
        writer(JointState_PubSubType(), rosTopic(ns, side + "/joint_states"), Ros2Durability::kVolatile);
    arm->ee_writer =
        writer(PoseStamped_PubSubType(), rosTopic(ns, side + "/ee_pose"), Ros2Durability::kVolatile);
    arm->description_writer =
        writer(std_msgs::msg::dds_::String_PubSubType(), rosTopic(ns, side + "/robot_description"),
               Ros2Durability::kTransientLocal);
  }
  target_pose_writer_ =
      writer(PoseStamped_PubSubType(), rosTopic(ns, "slave/target_pose"), Ros2Durability::kVolatile);
  target_twist_writer_ =
      writer(TwistStamped_PubSubType(), rosTopic(ns, "slave/target_twist"), Ros2Durability::kVolatile);
  if (deployment.force_feedback.enabled) {
    slave_wrench_sub_ = std::make_unique<transport::Subscriber<msg::Wrench>>(
        system, latestOnly(transport::topics::kSlaveWrench, 1));
    master_force_sub_ = std::make_unique<transport::Subscriber<msg::Wrench>>(
        system, latestOnly(transport::topics::kMasterForce, 1));
    slave_wrench_writer_ =
        writer(WrenchStamped_PubSubType(), rosTopic(ns, "slave/wrench"), Ros2Durability::kVolatile);
    master_force_writer_ =
        writer(WrenchStamped_PubSubType(), rosTopic(ns, "master/force"), Ros2Durability::kVolatile);
  }
  // ROS 2 conventions: TF and diagnostics are global topics.
  tf_writer_ = writer(tf2_msgs::msg::dds_::TFMessage_PubSubType(), "rt/tf", Ros2Durability::kVolatile);
  tf_static_writer_ =
      writer(tf2_msgs::msg::dds_::TFMessage_PubSubType(), "rt/tf_static", Ros2Durability::kTransientLocal);
  diagnostics_writer_ = writer(diagnostic_msgs::msg::dds_::DiagnosticArray_PubSubType(), "rt/diagnostics",
                               Ros2Durability::kVolatile);
}

std::vector<std::string> Ros2Mirror::topics() const { return topics_; }

void Ros2Mirror::publishLatched(std::int64_t now_ns) {
  for (Arm* arm : {&master_, &slave_}) {
    ros_msg::String description;
    description.data(urdf::toUrdf(arm->robot));
    if (!arm->description_writer->write(&description))
      throw std::runtime_error("cannot write " + arm->description_writer->get_topic()->get_name());
  }
  ros_msg::TFMessage fixed;
  // The world frame is the slave's base; the master is placed beside it, turned as the index
  // rotation turns its motions, so both arms move alike in one view.
  fixed.transforms().push_back(
      toTransform(Eigen::Isometry3d::Identity(), now_ns, "world", slave_.tree.base_link));
  Eigen::Isometry3d world_T_master = Eigen::Isometry3d::Identity();
  world_T_master.linear() = slave_base_R_master_base_;
  world_T_master.translation() =
      Eigen::Vector3d(settings_.master_base_offset_m[0], settings_.master_base_offset_m[1],
                      settings_.master_base_offset_m[2]);
  fixed.transforms().push_back(toTransform(world_T_master, now_ns, "world", master_.tree.base_link));
  appendStaticTransforms(master_.tree, now_ns, fixed);
  appendStaticTransforms(slave_.tree, now_ns, fixed);
  if (!tf_static_writer_->write(&fixed)) throw std::runtime_error("cannot write rt/tf_static");
}

void Ros2Mirror::republish(Arm& arm, transport::Subscriber<msg::JointState>& subscriber) {
  if (!subscriber.take(joint_in_)) return;
  const std::vector<double>& q = joint_in_.position();
  const int joints = arm.robot.model.jointCount();
  if (static_cast<int>(q.size()) != joints) {
    ++counts_.refused;
    return;
  }
  const std::int64_t stamp = sampleTimeNs(joint_in_, arm.slave);
  toJointState(joint_in_, stamp, arm.robot.joint_names, joint_out_);
  arm.q = Eigen::Map<const Eigen::VectorXd>(q.data(), joints);
  kin::forwardKinematics(arm.robot.model, arm.q, arm.chain);
  toPoseStamped(arm.chain.base_T_ee(), stamp, arm.tree.base_link, pose_out_);
  if (!toMovingTransforms(arm.tree, q, stamp, tf_out_)) {
    ++counts_.refused;
    return;
  }
  const bool written =
      arm.joint_writer->write(&joint_out_) && arm.ee_writer->write(&pose_out_) && tf_writer_->write(&tf_out_);
  if (!written) {
    ++counts_.refused;
    return;
  }
  ++*arm.count;
  ++counts_.tf;
}

void Ros2Mirror::republish(transport::Subscriber<msg::Wrench>& subscriber, dds::DataWriter* writer,
                           const std::string& frame) {
  if (!subscriber.take(wrench_in_)) return;
  toWrenchStamped(wrench_in_, frame, wrench_out_);
  if (writer->write(&wrench_out_)) {
    ++counts_.wrenches;
  } else {
    ++counts_.refused;
  }
}

void Ros2Mirror::tick(std::int64_t now_ns) {
  republish(master_, master_sub_);
  republish(slave_, slave_sub_);
  if (slave_wrench_sub_) republish(*slave_wrench_sub_, slave_wrench_writer_, slave_.tree.base_link);
  if (master_force_sub_) republish(*master_force_sub_, master_force_writer_, master_.tree.base_link);
  if (command_sub_.take(command_in_)) {
    toTargetPose(command_in_, slave_.tree.base_link, pose_out_);
    toTargetTwist(command_in_, slave_.tree.base_link, twist_out_);
    if (target_pose_writer_->write(&pose_out_) && target_twist_writer_->write(&twist_out_)) {
      ++counts_.target;
    } else {
      ++counts_.refused;
    }
  }
  // The newest Status of each station heard since the last tick, one DiagnosticStatus each.
  auto& statuses = diagnostics_out_.status();
  statuses.clear();
  while (status_sub_.take(status_in_)) {
    ros_msg::DiagnosticStatus status;
    toDiagnosticStatus(status_in_, status);
    auto same = std::find_if(statuses.begin(), statuses.end(),
                             [&](const ros_msg::DiagnosticStatus& s) { return s.name() == status.name(); });
    if (same != statuses.end()) {
      *same = std::move(status);
    } else if (statuses.size() < kStatusSlots) {  // a foreign writer inventing names cannot grow it
      statuses.push_back(std::move(status));
    }
  }
  if (!statuses.empty()) {
    diagnostics_out_.header().stamp(rosTime(now_ns));
    diagnostics_out_.header().frame_id("");
    if (diagnostics_writer_->write(&diagnostics_out_)) {
      ++counts_.diagnostics;
    } else {
      ++counts_.refused;
    }
  }
}

}  // namespace teleop::ros2_mirror
