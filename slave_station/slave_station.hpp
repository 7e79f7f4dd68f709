#pragma once
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "slave_controller.hpp"
#include "slave_driver.hpp"
#include "teleop/bilateral/passivity_port.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/Wrench.h"
#include "teleop/station/cycle_ceiling.hpp"
#include "teleop/station/operator_channel.hpp"
#include "teleop/station/reception_cycle.hpp"
#include "teleop/station/status_publisher.hpp"
#include "teleop/station/stop_request.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::slave {

/// The slave station: CartesianCommand -> SlaveController (IK, limits) -> driver -> slave
/// JointState and Status. A station shell like the others (docs/architecture.md): its params,
/// its robot, an injected driver, the transport; the constructor sets everything up and throws
/// with context on any failure; run() loops at the configured rate until stop() or
/// SIGINT/SIGTERM.
class SlaveStation {
 public:
  /// Takes ownership of the driver; its first read() is where the set-point starts.
  SlaveStation(const config::SlaveStationConfig& slave_config, const config::RobotConfig& robot,
               std::unique_ptr<SlaveDriver> driver, const transport::TransportConfig& transport_config,
               const std::string& station_name, const std::string& state_dir);
  /// Stops the reception cycles first: none may run while the members go.
  ~SlaveStation();

  /// Returns the process exit code.
  int run();
  /// Ends run() within one loop wake-up (50 ms); from any thread.
  void stop() { stop_.request(); }

 private:
  friend class station::OperatorChannel;  // calls the four reactions below
  void onEstop() { controller_.estop(); }
  bool estopped() const { return controller_.state() == SlaveState::kEstopped; }
  /// Clears an e-stop or a fault; after a driver fault only once the driver recovers.
  void onReset();
  bool driverFaulted() const;
  /// A driver call failed: fault (no more writes), keeping the driver's text for Status.
  void onDriverFault();
  station::CommandReply onCommand(const msg::OperatorCommand& command);
  /// Takes every command waiting; each is judged and counted, the newest accepted one wins.
  /// True if one was accepted by the stream guard.
  bool handleCartesianCommands(std::int64_t now_wall_ns);
  void publishJointState(std::int64_t now_wall_ns);
  /// The EE contact wrench from the driver's joint efforts (force feedback on), and the slave's
  /// passivity controller: while engaged, the slave yields along the contact force by as much as
  /// keeps its port's output energy within the master's input (yield_offset_, added to every
  /// target); the offset is dropped whenever the slave stops following (the next anchor is at its
  /// pose).
  void publishWrench(std::int64_t now_wall_ns);
  void publishStatus(std::int64_t now_wall_ns, bool force);
  /// Why the slave holds or faulted ("" otherwise): Status hold_reason.
  const char* reasonText() const;
  /// The same with the fault's detail (which joint, how far): logs and the Status message.
  std::string reasonDetail() const;

  using Clock = std::chrono::steady_clock;
  /// When the watchdog cycle is due: a period after the last cycle, half a period more while
  /// commands stream in (a command a little late then gets no extra cycle just before it).
  Clock::time_point nextTick() const {
    return last_cycle_ + (last_cycle_had_command_ ? period_ + period_ / 2 : period_);
  }
  /// One control cycle, timed when it runs: controller (IK, limits, timeout), driver, JointState, Status.
  void runCycle(bool had_command);
  /// command_sub_'s arrival cycle: the commands are handled, and the control cycle runs, on the
  /// reception thread that delivered them, unless the loop holds the cycle or the rate ceiling
  /// says wait (then the loop does it, as it does every tick).
  static bool onCommandArrival(void* self);

  station::StopRequest stop_;
  std::string name_;
  config::SlaveStationConfig config_;
  config::RobotConfig robot_;
  std::unique_ptr<SlaveDriver> driver_;
  kin::JointVector q_measured_;  ///< the driver's joints, read after each set-point
  SlaveController controller_;
  kin::ChainData measured_data_;

  transport::Participant participant_;
  std::int64_t started_wall_ns_;
  // Before the subscriber: outlives its reception threads.
  station::ReceptionCycle reception_;
  transport::Subscriber<msg::CartesianCommand> command_sub_;
  station::OperatorChannel operator_;
  transport::Publisher<msg::JointState> joint_pub_;
  std::optional<transport::Publisher<msg::Wrench>> wrench_pub_;  ///< force feedback on only
  station::StatusPublisher status_pub_;
  station::StreamGuard command_guard_;

  msg::CartesianCommand command_msg_;
  transport::SampleOrigin command_origin_;
  msg::JointState joint_msg_;
  msg::Wrench wrench_msg_;
  kin::JointVector q_setpoint_, qdot_measured_;
  kin::JointVector effort_measured_;
  kin::Jacobian jacobian_measured_;
  bilateral::PassivityPort slave_port_;
  double master_energy_in_ = 0.0;  ///< the master port's E_in, as the newest command carries it [J]
  Eigen::Vector3d yield_offset_ =
      Eigen::Vector3d::Zero();  ///< the controller's displacement of the target [m]
  Eigen::Vector3d yield_velocity_ = Eigen::Vector3d::Zero();  ///< its rate in the last cycle [m/s]
  double max_yield_speed_;  ///< [m/s] half the EE speed bound: a yield never makes a command too fast
  std::uint64_t wrench_sequence_ = 0;
  std::uint64_t wrench_write_failures_ = 0;
  std::int64_t last_source_time_ns_ = 0;
  std::uint64_t joint_sequence_ = 0;
  std::uint64_t joint_write_failures_ = 0;
  SlaveState reported_state_ = SlaveState::kIdle;
  // The cycle's timing (guarded by reception_ like the rest of the state).
  Clock::duration period_;         ///< 1 / rate_hz: the watchdog tick
  station::CycleCeiling ceiling_;  ///< max_cycle_rate_hz, max_cycle_burst
  Clock::time_point last_cycle_;
  bool last_cycle_had_command_ = false;
  std::uint64_t cycles_ = 0;
  std::string driver_fault_text_;  ///< why the driver failed (reasonDetail)
};

}  // namespace teleop::slave
