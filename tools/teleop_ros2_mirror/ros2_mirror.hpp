#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ros2_conversion.hpp"
#include "ros2_domain.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::ros2_mirror {

/// "rt/<namespace>/<name>" ("rt/<name>" without a namespace): the DDS topic of ROS 2 topic
/// /<namespace>/<name>.
std::string rosTopic(const std::string& ros_namespace, const std::string& name);

/// Samples republished on each ROS 2 topic since start.
struct MirrorCounts {
  std::uint64_t master_joint_states = 0, slave_joint_states = 0, target = 0, diagnostics = 0, tf = 0;
  std::uint64_t wrenches = 0;  ///< slave wrench and master force samples (force feedback on)
  std::uint64_t refused =
      0;  ///< samples that could not be converted (a joint count unlike the robot file's) or written
};

/// The ROS 2 mirror: reads the system as a read-only observer (subscribers only, latest value
/// of each stream) and republishes the newest samples in ROS 2 naming on `ros` at each tick().
/// It holds no writer on the system's domain, so it cannot command a station; a slow ROS 2
/// reader slows only the mirror's own thread.
class Ros2Mirror {
 public:
  /// Creates the readers on `system` and the writers on `ros`. Throws TransportError /
  /// std::runtime_error.
  Ros2Mirror(transport::Participant& system, Ros2Domain& ros, const config::DeploymentConfig& deployment,
             const config::RobotConfig& master, const config::RobotConfig& slave);

  /// robot_description of both arms and tf_static (every fixed joint, and world -> both bases),
  /// transient local: a ROS 2 tool that joins later gets them too. Throws std::runtime_error
  /// when a writer refuses them.
  void publishLatched(std::int64_t now_ns);

  /// Republishes what arrived since the last tick: joint states, EE poses, TF, the commanded
  /// target pose and twist, with force feedback on the slave's wrench and the force for the
  /// master, and one DiagnosticArray of the stations heard.
  void tick(std::int64_t now_ns);

  const MirrorCounts& counts() const { return counts_; }
  /// The ROS 2 topics written, in DDS naming.
  std::vector<std::string> topics() const;

 private:
  struct Arm {
    const config::RobotConfig& robot;
    urdf::UrdfTree tree;
    kin::ChainData chain;
    kin::JointVector q;
    bool slave;
    eprosima::fastdds::dds::DataWriter* joint_writer;
    eprosima::fastdds::dds::DataWriter* ee_writer;
    eprosima::fastdds::dds::DataWriter* description_writer;
    std::uint64_t* count;
  };
  void republish(Arm& arm, transport::Subscriber<msg::JointState>& subscriber);
  /// The newest sample of a force feedback stream, if one arrived, as a WrenchStamped in `frame`.
  void republish(transport::Subscriber<msg::Wrench>& subscriber, eprosima::fastdds::dds::DataWriter* writer,
                 const std::string& frame);

  const config::Ros2MirrorSettings settings_;
  const Eigen::Matrix3d slave_base_R_master_base_;
  Ros2Domain& ros_;
  std::vector<std::string> topics_;
  eprosima::fastdds::dds::DataWriter* tf_writer_;
  eprosima::fastdds::dds::DataWriter* tf_static_writer_;
  eprosima::fastdds::dds::DataWriter* target_pose_writer_;
  eprosima::fastdds::dds::DataWriter* target_twist_writer_;
  eprosima::fastdds::dds::DataWriter* diagnostics_writer_;
  eprosima::fastdds::dds::DataWriter* slave_wrench_writer_ = nullptr;  ///< force feedback on only
  eprosima::fastdds::dds::DataWriter* master_force_writer_ = nullptr;
  MirrorCounts counts_;
  Arm master_, slave_;
  transport::Subscriber<msg::JointState> master_sub_;
  transport::Subscriber<msg::JointState> slave_sub_;
  transport::Subscriber<msg::CartesianCommand> command_sub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  std::unique_ptr<transport::Subscriber<msg::Wrench>> slave_wrench_sub_, master_force_sub_;
  // Reused between ticks.
  msg::JointState joint_in_;
  msg::CartesianCommand command_in_;
  msg::StationStatus status_in_;
  msg::Wrench wrench_in_;
  ros_msg::JointState joint_out_;
  ros_msg::PoseStamped pose_out_;
  ros_msg::TwistStamped twist_out_;
  ros_msg::WrenchStamped wrench_out_;
  ros_msg::TFMessage tf_out_;
  ros_msg::DiagnosticArray diagnostics_out_;
};

}  // namespace teleop::ros2_mirror
