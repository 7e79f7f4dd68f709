#pragma once
#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::launch {

/// Records what crosses DDS into the CSV files of docs/recordings.md: the master and slave joint
/// states (and their FK), the Cartesian commands, every status report, the end-to-end latency and,
/// with force feedback, the slave's wrench and the force sent to the master.
/// Every row ends with the sample's DDS writer (GUID) and its arrival time on the recorder's
/// monotonic clock, so a test can tell writers apart and judge per unit of real time even when a
/// station's wall clock is stepped.
///
/// It can listen through more than one participant: join() adds one beside the first (a
/// participant whose DDS Security handshake with a station stalled stays deaf to it; a new one
/// makes new handshakes, and keeping the first loses nothing it still hears). A sample is written
/// once: one older than or equal to the newest written from its writer (by the writer's RTPS
/// sequence number) is counted as a duplicate and dropped.
class Recorder {
 public:
  static constexpr std::size_t kMaxParticipants = 3;

  Recorder(transport::Participant& participant, const config::RobotConfig& master,
           const config::RobotConfig& slave, const std::string& out_dir);
  ~Recorder();

  bool canJoin() const { return sources_.size() < kMaxParticipants; }
  /// Listens through one more participant made from `config`; "" on success, else why not.
  std::string join(const transport::TransportConfig& config);
  std::size_t participants() const { return sources_.size(); }
  /// Samples dropped because another participant had delivered them first.
  std::uint64_t duplicates() const { return duplicates_; }
  /// Samples written first through each participant, in join order.
  std::vector<std::uint64_t> samplesByParticipant() const;

  /// Takes and writes every sample that arrived since the last call.
  void poll();
  void flush();

  std::uint64_t masterSamples() const { return master_rows_; }
  std::uint64_t slaveSamples() const { return slave_rows_; }
  std::uint64_t commandSamples() const { return command_rows_; }
  std::uint64_t wrenchSamples() const { return wrench_rows_; }
  std::uint64_t forceSamples() const { return force_rows_; }
  /// Whether a Status of this station was recorded (its participant and the recorder's talk).
  bool heardStation(const std::string& name) const { return statusSamples(name) > 0; }
  /// Status samples of this station written so far.
  std::uint64_t statusSamples(const std::string& name) const {
    const auto it = status_rows_.find(name);
    return it == status_rows_.end() ? 0 : it->second;
  }
  /// End-to-end latencies seen so far [ns], for progress lines.
  const std::vector<std::int64_t>& latencies() const { return latencies_ns_; }

 private:
  void writeMaster(const msg::JointState& sample);
  void writeSlave(const msg::JointState& sample);
  void writeCommand(const msg::CartesianCommand& sample);
  void writeStatus(const msg::StationStatus& sample);
  /// One row of slave_wrench.csv or master_force.csv.
  void writeWrench(std::ofstream& out, const msg::Wrench& sample);
  /// ",<writer GUID>,<arrival_mono_ns>\n": the end of every row.
  void endRow(std::ofstream& out) const;
  /// True when origin_ is newer than what was written from its writer (and records it as written).
  bool firstDelivery();
  /// Takes every waiting sample of `subscriber` into `sample`; each first delivery is counted in
  /// `first_deliveries` and written by `write()`.
  template <class T, class Write>
  void drain(transport::Subscriber<T>& subscriber, T& sample, std::uint64_t& first_deliveries,
             Write&& write) {
    while (subscriber.take(sample, origin_)) {
      if (!firstDelivery()) continue;
      ++first_deliveries;
      write();
    }
  }

  /// One participant's readers; a joined participant is owned here (destroyed after its readers).
  struct Source {
    Source(transport::Participant& participant, std::unique_ptr<transport::Participant> owned);
    std::unique_ptr<transport::Participant> owned;
    transport::Subscriber<msg::JointState> master_sub;
    transport::Subscriber<msg::JointState> slave_sub;
    transport::Subscriber<msg::CartesianCommand> command_sub;
    transport::Subscriber<msg::StationStatus> status_sub;
    transport::Subscriber<msg::Wrench> wrench_sub;
    transport::Subscriber<msg::Wrench> force_sub;
    std::uint64_t first_deliveries = 0;
  };

  const config::RobotConfig& master_;
  const config::RobotConfig& slave_;
  kin::ChainData master_data_, slave_data_;
  std::vector<std::unique_ptr<Source>> sources_;
  std::ofstream master_csv_, slave_csv_, master_ee_csv_, slave_ee_csv_, command_csv_, status_csv_,
      latency_csv_, wrench_csv_, force_csv_;
  msg::JointState joint_msg_;
  msg::CartesianCommand command_msg_;
  msg::StationStatus status_msg_;
  msg::Wrench wrench_msg_;
  std::map<std::string, std::uint64_t> status_rows_;                      ///< by station name
  transport::SampleOrigin origin_;                                        ///< of the sample being written
  std::string writer_text_;                                               ///< toString(origin_.writer_guid)
  std::map<std::array<std::uint8_t, 16>, std::uint64_t> newest_written_;  ///< per writer GUID
  std::uint64_t duplicates_ = 0;
  std::uint64_t master_rows_ = 0, slave_rows_ = 0, command_rows_ = 0, wrench_rows_ = 0, force_rows_ = 0;
  std::int64_t last_slave_source_ns_ = 0;
  std::vector<std::int64_t> latencies_ns_;
};

}  // namespace teleop::launch
