#pragma once
#include <array>
#include <optional>
#include <string>

#include "mapper_core.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "teleop/station/operator_channel.hpp"
#include "teleop/station/reception_cycle.hpp"
#include "teleop/station/status_publisher.hpp"
#include "teleop/station/stop_request.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::mapper {

/// The mapper process: DDS glue around MapperCore (CSPM, eqs 4.1-4.3, and the clutch rules).
/// master JointState -> MapperCore -> CartesianCommand in the slave base frame. It reads the
/// slave's JointState to anchor the indexing at the slave's pose, and the slave's Status (only
/// from the slave's own participant) to re-anchor when the slave holds. It can run on the master
/// host or the slave host. A station shell like the others (docs/architecture.md): its params,
/// both robots, the transport; the mapper has no driver.
class MapperNode {
 public:
  MapperNode(const config::MapperConfig& mapper_config, const config::RobotConfig& master_robot,
             const config::RobotConfig& slave_robot, const transport::TransportConfig& transport_config,
             const std::string& station_name, const std::string& state_dir);
  /// Stops the reception cycles first: none may run while the members go.
  ~MapperNode();

  /// Loops until stop() or SIGINT/SIGTERM. Returns the exit code.
  int run();
  /// Ends run() within one loop wake-up; from any thread.
  void stop() { stop_.request(); }

 private:
  friend class station::OperatorChannel;  // calls the three reactions below
  void onEstop() { core_.estop(); }
  void onReset() { core_.reset(); }
  station::CommandReply onCommand(const msg::OperatorCommand& command);
  void handleSlaveJointState(std::int64_t now_wall_ns);
  void handleSlaveStatus(std::int64_t now_mono_ns);
  void handleMasterJointState(std::int64_t now_wall_ns);
  /// Force feedback: the slave's newest wrench, from the slave it follows, to the master's frame.
  void handleSlaveWrench(std::int64_t now_wall_ns);
  void publishCommand(const mapping::MappingOutput& output, std::int64_t source_time_ns,
                      std::int64_t now_wall_ns);
  void publishStatus(std::int64_t now_wall_ns, bool force);
  /// One cycle: operator commands, slave state and status, master samples (each a command),
  /// the master timeout, state logs, Status. On the loop thread or, for a master sample, on the
  /// reception thread that delivered it (onMasterArrival).
  void cycle();
  /// master_sub_'s arrival cycle: runs cycle() on the reception thread unless the loop holds it.
  static bool onMasterArrival(void* self);

  station::StopRequest stop_;
  std::string name_;
  config::MapperConfig config_;
  config::RobotConfig master_robot_;
  config::RobotConfig slave_robot_;
  MapperCore core_;

  transport::Participant participant_;
  // Before the subscribers: outlives their reception threads.
  station::ReceptionCycle reception_;
  station::OperatorChannel operator_;
  transport::Subscriber<msg::JointState> master_sub_;
  transport::Subscriber<msg::JointState> slave_sub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  transport::Publisher<msg::CartesianCommand> command_pub_;
  // Force feedback on only.
  std::optional<transport::Subscriber<msg::Wrench>> wrench_sub_;
  std::optional<transport::Publisher<msg::Wrench>> force_pub_;
  station::StatusPublisher status_pub_;
  station::StreamGuard master_guard_;
  station::StreamGuard slave_guard_;
  station::StreamGuard wrench_guard_;

  msg::JointState master_msg_, slave_msg_;
  transport::SampleOrigin master_origin_, slave_origin_, status_origin_;
  msg::StationStatus slave_status_msg_;
  msg::CartesianCommand command_msg_;
  msg::Wrench wrench_msg_, force_msg_;
  transport::SampleOrigin wrench_origin_;
  std::uint64_t force_sequence_ = 0;
  double master_energy_in_ = 0.0;     ///< the newest accepted master JointState's energy_in_j [J]
  std::uint64_t foreign_wrench_ = 0;  ///< wrenches not from the configured slave
  kin::JointVector q_master_, q_slave_;
  std::int64_t time_origin_ns_ = 0;
  std::uint64_t command_sequence_ = 0;
  std::uint64_t write_failures_ = 0;
  std::uint64_t foreign_status_ = 0;
  std::uint64_t foreign_slave_state_ = 0;  ///< slave joint states not from the configured slave
  /// The configured slave's participant (GUID of its Status writer; the prefix counts).
  std::optional<std::array<std::uint8_t, 16>> slave_participant_;
  std::int64_t slave_state_mono_ns_ = 0;  ///< arrival of its last accepted joint state
  bool reported_timeout_ = false;
  bool was_engaged_ = false;
  bool was_estopped_ = false;
};

}  // namespace teleop::mapper
