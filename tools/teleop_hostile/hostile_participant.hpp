#pragma once
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <memory>
#include <string>
#include <vector>

#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "teleop/transport/transport_config.hpp"

namespace teleop::hostile {

/// A foreign DDS participant on the system's domain: Fast DDS used directly (factory, XML
/// profiles, its own DataWriters), with the project's generated types, QoS profile file and
/// topic names, and none of the project's transport classes. Whatever the stations accept from
/// it they would accept from any buggy, misconfigured or hostile program on the network.
/// Set-up errors throw std::runtime_error naming the entity.
class HostileParticipant {
 public:
  HostileParticipant(const transport::TransportConfig& config, const config::RobotConfig& slave_robot);
  ~HostileParticipant();
  HostileParticipant(const HostileParticipant&) = delete;
  HostileParticipant& operator=(const HostileParticipant&) = delete;

  /// A new DataWriter on "<prefix>/<suffix>" with the named <data_writer> profile; printed as a
  /// JSON line {"event": "writer", "topic": ..., "guid": ...} (the GUID the recorder writes in its
  /// `writer` column). Several writers per topic may exist (writer restart, second writer).
  eprosima::fastdds::dds::DataWriter* createWriter(const std::string& suffix, const std::string& profile);
  /// Status writers publish in this DDS partition (the stations publish their Status in the
  /// partition of their own name): the one of the station a forged report impersonates.
  void setStatusPartition(const std::string& partition) { status_partition_ = partition; }
  void deleteWriter(eprosima::fastdds::dds::DataWriter* writer);

  /// Waits until `writer` matched at least `readers` readers, or `timeout_s`; true if matched.
  bool waitForReaders(eprosima::fastdds::dds::DataWriter* writer, int readers, double timeout_s);

  /// Newest slave JointState seen (taken from its topic), or false when none came within
  /// `timeout_s`. `base_T_ee` is its FK in the slave base frame. The first call subscribes (and
  /// takes the samples that arrive from then on).
  bool slaveEe(kin::Transform& base_T_ee, double timeout_s);

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& suffix);
  void createSlaveReader();

  transport::TransportConfig config_;
  const config::RobotConfig& slave_robot_;
  kin::ChainData slave_data_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::string status_partition_ = "slave";
  eprosima::fastdds::dds::Publisher* status_publisher_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;
  std::vector<eprosima::fastdds::dds::DataWriter*> writers_;
  eprosima::fastdds::dds::DataReader* slave_reader_ = nullptr;
  msg::JointState slave_msg_;
  bool have_slave_ = false;
};

/// Wall-clock and monotonic time now [ns].
std::int64_t wallNs();
std::int64_t monoNs();

/// Prints one JSON line {"event": EVENT, "wall_ns": ..., "mono_ns": ..., EXTRA} on stdout and
/// flushes: the test reads when the attack did what from these lines.
void report(const std::string& event, const std::string& extra_json_fields = "");

}  // namespace teleop::hostile
