#pragma once
#include <memory>
#include <string>

#include "master_core.hpp"
#include "master_driver.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/station/operator_channel.hpp"
#include "teleop/station/status_publisher.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"

namespace teleop::master {

/// The master station process: reads the master arm through a MasterDriver and publishes its
/// JointState at the configured rate; an ENGAGE starts an autonomous driver's motion.
class MasterStation {
 public:
  /// Takes ownership of the driver. Throws with context on any set-up failure.
  MasterStation(const config::DeploymentConfig& deployment, const config::RobotConfig& robot,
                std::unique_ptr<MasterDriver> driver, const transport::TransportConfig& transport_config,
                const std::string& station_name, bool exit_at_end, const std::string& state_dir);

  /// Loops until SIGINT/SIGTERM (or the driver finished, with exit_at_end). Returns the exit code.
  int run();

 private:
  friend class station::OperatorChannel;  // calls the three reactions below
  void onEstop();
  void onReset();
  station::CommandReply onCommand(const msg::OperatorCommand& command);

  std::string name_;
  config::MasterStationConfig config_;
  int joint_count_;
  std::unique_ptr<MasterDriver> driver_;
  bool exit_at_end_;
  MasterCore core_;  ///< engage and e-stop rules

  transport::Participant participant_;
  std::int64_t started_ns_;
  station::OperatorChannel operator_;
  transport::Publisher<msg::JointState> joint_pub_;
  station::StatusPublisher status_pub_;

  msg::JointState joint_msg_;
  kin::JointVector q_, qdot_;
  std::uint64_t sequence_ = 0;
  std::uint64_t write_failures_ = 0;
};

}  // namespace teleop::master
