#pragma once
#include <string>

#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/mapping/cartesian_mapper.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/station/status_publisher.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::mapper {

/// The mapper process (CSPM, eqs 4.1-4.3): master JointState -> master FK -> scaling and
/// indexing (CartesianMapper) -> CartesianCommand in the slave base frame. It reads the slave's
/// JointState only to anchor the indexing at the slave's pose when the operator engages, and
/// re-anchors whenever the slave reports that it is holding (a restarted station, a stream
/// that stopped), so the slave never jumps. It can run on the master host or the slave host.
class MapperNode {
 public:
  MapperNode(const config::DeploymentConfig& deployment, const config::MapperConfig& mapper_config,
             const transport::TransportConfig& transport_config, const std::string& station_name);

  /// Loops until SIGINT/SIGTERM. Returns the exit code.
  int run();

 private:
  void handleOperatorCommands();
  void handleSlaveJointState(std::int64_t now_ns);
  void handleSlaveStatus();
  void handleMasterJointState(std::int64_t now_ns);
  void publishCommand(const mapping::MappingOutput& output, std::int64_t source_time_ns, std::int64_t now_ns);
  void publishStatus(std::int64_t now_ns, bool force);
  /// Where the slave side of a new anchor comes from.
  enum class SlaveAnchor {
    kSlavePose,   ///< the slave's measured EE: it is holding and waits for commands that start there
    kLastTarget,  ///< the last commanded target: the slave is still following, continue seamlessly
  };
  void tryEngage(double time);

  std::string name_;
  config::MapperConfig config_;
  config::RobotConfig master_robot_;
  config::RobotConfig slave_robot_;
  kin::ChainData master_data_;
  kin::ChainData slave_data_;
  mapping::CartesianMapper mapper_;

  transport::Participant participant_;
  transport::Subscriber<msg::JointState> master_sub_;
  transport::Subscriber<msg::JointState> slave_sub_;
  transport::Subscriber<msg::OperatorCommand> operator_sub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  transport::Publisher<msg::CartesianCommand> command_pub_;
  station::StatusPublisher status_pub_;
  station::StreamGuard master_guard_;
  station::StreamGuard slave_guard_;

  msg::JointState master_msg_, slave_msg_;
  msg::OperatorCommand operator_msg_;
  msg::StationStatus slave_status_msg_;
  msg::CartesianCommand command_msg_;
  kin::JointVector q_master_, q_slave_;
  bool have_master_ = false;
  bool have_slave_ = false;
  bool engage_requested_ = false;  ///< the operator wants to be engaged (survives re-anchoring)
  bool reanchor_pending_ = false;
  SlaveAnchor anchor_source_ = SlaveAnchor::kSlavePose;
  std::int64_t time_origin_ns_ = 0;
  std::uint64_t command_sequence_ = 0;
  std::uint64_t write_failures_ = 0;
  std::uint64_t reanchors_ = 0;
  std::uint64_t master_timeouts_ = 0;
  bool master_timed_out_ = false;
};

}  // namespace teleop::mapper
