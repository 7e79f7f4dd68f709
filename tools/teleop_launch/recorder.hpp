#pragma once
#include <cstdint>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"

namespace teleop::launch {

/// Records what crosses DDS into the CSV files of docs/recordings.md: the master and slave joint
/// states (and their FK), the Cartesian commands, every status report and the end-to-end latency.
/// Every row ends with the sample's DDS writer (GUID) and its arrival time on the recorder's
/// monotonic clock, so a test can tell writers apart and judge per unit of real time even when a
/// station's wall clock is stepped.
class Recorder {
 public:
  Recorder(transport::Participant& participant, const config::RobotConfig& master, const config::RobotConfig& slave,
           const std::string& out_dir);

  /// Takes and writes every sample that arrived since the last call.
  void poll();
  void flush();

  std::uint64_t masterSamples() const { return master_rows_; }
  std::uint64_t slaveSamples() const { return slave_rows_; }
  std::uint64_t commandSamples() const { return command_rows_; }
  /// Whether a Status of this station was recorded (its participant and the recorder's talk).
  bool heardStation(const std::string& name) const { return stations_heard_.count(name) > 0; }
  /// End-to-end latencies seen so far [ns], for progress lines.
  const std::vector<std::int64_t>& latencies() const { return latencies_ns_; }

 private:
  void writeMaster(const msg::JointState& sample);
  void writeSlave(const msg::JointState& sample);
  void writeCommand(const msg::CartesianCommand& sample);
  void writeStatus(const msg::StationStatus& sample);
  /// ",<writer GUID>,<arrival_mono_ns>\n": the end of every row.
  void endRow(std::ofstream& out) const;

  const config::RobotConfig& master_;
  const config::RobotConfig& slave_;
  kin::ChainData master_data_, slave_data_;
  transport::Subscriber<msg::JointState> master_sub_;
  transport::Subscriber<msg::JointState> slave_sub_;
  transport::Subscriber<msg::CartesianCommand> command_sub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  std::ofstream master_csv_, slave_csv_, master_ee_csv_, slave_ee_csv_, command_csv_, status_csv_, latency_csv_;
  msg::JointState joint_msg_;
  msg::CartesianCommand command_msg_;
  msg::StationStatus status_msg_;
  std::set<std::string> stations_heard_;
  transport::SampleOrigin origin_;  ///< of the sample being written
  std::string writer_text_;         ///< toString(origin_.writer_guid)
  std::uint64_t master_rows_ = 0, slave_rows_ = 0, command_rows_ = 0;
  std::int64_t last_slave_source_ns_ = 0;
  std::vector<std::int64_t> latencies_ns_;
};

}  // namespace teleop::launch
