#pragma once
#include <memory>
#include <optional>
#include <string>

#include "master_core.hpp"
#include "master_driver.hpp"
#include "teleop/bilateral/force_gate.hpp"
#include "teleop/bilateral/force_limiter.hpp"
#include "teleop/bilateral/passivity_port.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/Wrench.h"
#include "teleop/station/operator_channel.hpp"
#include "teleop/station/status_publisher.hpp"
#include "teleop/station/stop_request.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::master {

/// The master station: reads the master arm through a MasterDriver and publishes its
/// JointState at the configured rate; an ENGAGE starts an autonomous driver's motion. With force
/// feedback on it displays the mapper's force on the driver every cycle, as joint torques J^T f,
/// through the gate (engaged and clutched in, not e-stopped, a fresh sample) and the bounds on its
/// norm and rate (docs/bilateral.md, "Safety"): zero at once whenever the gate closes. A station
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
  /// Force feedback, once per cycle after the sample went out: the newest force through the gate
  /// and the bounds onto the driver. False when the driver failed.
  bool displayForce(std::int64_t now_ns, double dt);
  /// The force path's counts for Status and the last log line.
  std::string forceSummary() const;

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
  // Force feedback (on when force_sub_ is).
  kin::ChainModel model_;
  kin::ChainData data_;
  kin::Jacobian jacobian_base_;
  kin::JointVector tau_;
  std::optional<transport::Subscriber<msg::Wrench>> force_sub_;
  station::StreamGuard force_guard_;
  bilateral::ForceGate force_gate_;
  bilateral::ForceLimiter force_limiter_;
  msg::Wrench force_msg_;
  transport::SampleOrigin force_origin_;
  bilateral::PassivityPort master_port_;
  Eigen::Vector3d force_desired_ = Eigen::Vector3d::Zero();  ///< the newest accepted sample's force [N]
  double slave_energy_in_ = 0.0;         ///< the slave port's E_in, as the newest sample carries it [J]
  double power_scale_ = 0.0;             ///< slave power per master power, from the newest sample
  std::int64_t force_measured_ns_ = -1;  ///< its slave measurement time; -1: none
  bilateral::ForceGateState gate_state_ = bilateral::ForceGateState::kNoSample;
  std::uint64_t force_cycles_passing_ = 0, force_cycles_zeroed_ = 0;
  double force_displayed_max_ = 0.0;
  std::uint64_t sequence_ = 0;
  std::uint64_t write_failures_ = 0;
  std::string driver_fault_;  ///< "" until a read failed
};

}  // namespace teleop::master
