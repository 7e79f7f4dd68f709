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
#include "teleop/station/stop_request.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"

namespace teleop::master {

/// The master station: reads the master arm through a MasterDriver and publishes its
/// JointState at the configured rate; an ENGAGE starts an autonomous driver's motion. A station
/// shell like the others (docs/architecture.md): its params, its robot, an injected driver, the
/// transport.
class MasterStation {
 public:
  /// Takes ownership of the driver. Throws with context on any set-up failure. `exit_at_end`:
  /// run() returns once the driver has played everything.
  MasterStation(const config::MasterStationConfig& master_config, const config::RobotConfig& robot,
                std::unique_ptr<MasterDriver> driver, const transport::TransportConfig& transport_config,
                const std::string& station_name, const std::string& state_dir, bool exit_at_end);

  /// Loops until stop() or SIGINT/SIGTERM (or the driver finished, with exit_at_end). Returns the
  /// exit code.
  int run();
  /// Ends run() within 50 ms; from any thread.
  void stop() { stop_.request(); }

 private:
  friend class station::OperatorChannel;  // calls the three reactions below
  void onEstop();
  void onReset();
  station::CommandReply onCommand(const msg::OperatorCommand& command);

  station::StopRequest stop_;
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
  std::string driver_fault_;  ///< "" until a read failed
};

}  // namespace teleop::master
