#include "hostile_participant.hpp"

#include <chrono>
#include <cstdio>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <thread>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/msg/StationStatusPubSubTypes.h"
#include "teleop/msg/WrenchPubSubTypes.h"
#include "teleop/transport/loopback_scope.hpp"
#include "teleop/transport/sample_origin.hpp"
#include "teleop/transport/security_properties.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop::hostile {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// The type a topic of the system carries, by its suffix (teleop/transport/topics.hpp).
dds::TypeSupport typeOf(const std::string& suffix) {
  namespace t = transport::topics;
  if (suffix == t::kMasterJointState.suffix || suffix == t::kSlaveJointState.suffix) {
    return dds::TypeSupport(new msg::JointStatePubSubType());
  }
  if (suffix == t::kSlaveCartesianCommand.suffix)
    return dds::TypeSupport(new msg::CartesianCommandPubSubType());
  if (suffix == t::kOperatorCommand.suffix) return dds::TypeSupport(new msg::OperatorCommandPubSubType());
  if (suffix == t::kStatus.suffix) return dds::TypeSupport(new msg::StationStatusPubSubType());
  if (suffix == t::kMasterForce.suffix || suffix == t::kSlaveWrench.suffix)
    return dds::TypeSupport(new msg::WrenchPubSubType());
  throw std::runtime_error("unknown topic suffix '" + suffix + "'");
}

std::string guidText(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::array<std::uint8_t, 16> octets{};
  for (std::size_t i = 0; i < 12; ++i) octets[i] = guid.guidPrefix.value[i];
  for (std::size_t i = 0; i < 4; ++i) octets[12 + i] = guid.entityId.value[i];
  return transport::toString(octets);
}

}  // namespace

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t monoNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void report(const std::string& event, const std::string& extra_json_fields) {
  std::printf("{\"event\": \"%s\", \"wall_ns\": %lld, \"mono_ns\": %lld%s%s}\n", event.c_str(),
              static_cast<long long>(wallNs()), static_cast<long long>(monoNs()),
              extra_json_fields.empty() ? "" : ", ", extra_json_fields.c_str());
  std::fflush(stdout);
}

HostileParticipant::HostileParticipant(const transport::TransportConfig& config,
                                       const config::RobotConfig& slave_robot)
    : config_(config), slave_robot_(slave_robot), slave_data_(slave_robot.model) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  transport::loadProfiles(config_);
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config_.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no participant profile '" + config_.participant_profile + "'");
  }
  // --identity: a peer that holds valid credentials of the deployment (issue 20, item 8).
  if (config_.security.enabled) transport::addSecurityProperties(qos, config_.security);
  // On an open deployment a process of this host joins the way its stations do: over the loopback
  // interface they are confined to (from beyond the host nothing reaches them: netns_open_scope).
  transport::applyOpenScope(qos, config_);
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config_.domain_id), qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a participant from profile '" + config_.participant_profile +
                             "' in domain " + std::to_string(config_.domain_id) +
                             (config_.security.enabled
                                  ? " with the credentials of '" + config_.security.identity + "'"
                                  : std::string()));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr)
    throw std::runtime_error("cannot create publisher/subscriber");
}

void HostileParticipant::createSlaveReader() {
  // Only the attacks that aim at the slave EE read its joint state: an identity without read
  // permission on it (a console) can run the others.
  dds::DataReaderQos reader_qos;
  const std::string reader_profile = transport::topics::kSlaveJointState.reader_profile;
  if (subscriber_->get_datareader_qos_from_profile(reader_profile, reader_qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no <data_reader profile_name=\"" + reader_profile + "\">");
  }
  reader_qos.data_sharing().off();  // taken through the transport: the writer's history is not ours to hold
  slave_reader_ =
      subscriber_->create_datareader(topic(transport::topics::kSlaveJointState.suffix), reader_qos);
  if (slave_reader_ == nullptr) throw std::runtime_error("cannot create the slave joint state reader");
}

HostileParticipant::~HostileParticipant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* HostileParticipant::topic(const std::string& suffix) {
  const std::string name = config_.topic_prefix + "/" + suffix;
  for (dds::Topic* t : topics_) {
    if (t->get_name() == name) return t;
  }
  dds::TypeSupport type = typeOf(suffix);
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + type.get_type_name());
  }
  dds::Topic* created = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw std::runtime_error("cannot create topic '" + name + "'");
  topics_.push_back(created);
  return created;
}

dds::DataWriter* HostileParticipant::createWriter(const std::string& suffix, const std::string& profile) {
  dds::Topic* t = topic(suffix);
  dds::Publisher* publisher = publisher_;
  if (suffix == transport::topics::kStatus.suffix) {
    if (status_publisher_ == nullptr) {
      dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
      qos.partition().push_back(status_partition_.c_str());
      status_publisher_ = participant_->create_publisher(qos);
      if (status_publisher_ == nullptr) throw std::runtime_error("cannot create the Status publisher");
    }
    publisher = status_publisher_;
  }
  dds::DataWriter* writer = publisher->create_datawriter_with_profile(t, profile);
  if (writer == nullptr) {
    throw std::runtime_error("cannot create a DataWriter on '" + t->get_name() + "' with profile '" +
                             profile + "'");
  }
  writers_.push_back(writer);
  report("writer", "\"topic\": \"" + t->get_name() + "\", \"profile\": \"" + profile + "\", \"guid\": \"" +
                       guidText(writer->guid()) + "\"");
  return writer;
}

void HostileParticipant::deleteWriter(dds::DataWriter* writer) {
  const std::string guid = guidText(writer->guid());
  publisher_->delete_datawriter(writer);
  for (auto it = writers_.begin(); it != writers_.end(); ++it) {
    if (*it == writer) {
      writers_.erase(it);
      break;
    }
  }
  report("writer_deleted", "\"guid\": \"" + guid + "\"");
}

bool HostileParticipant::waitForReaders(dds::DataWriter* writer, int readers, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  dds::PublicationMatchedStatus status;
  while (std::chrono::steady_clock::now() < deadline) {
    writer->get_publication_matched_status(status);
    if (status.current_count >= readers) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

bool HostileParticipant::slaveEe(kin::Transform& base_T_ee, double timeout_s) {
  if (slave_reader_ == nullptr) createSlaveReader();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  dds::SampleInfo info;
  const Eigen::Index joints = slave_robot_.model.jointCount();
  while (true) {
    while (slave_reader_->take_next_sample(&slave_msg_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && static_cast<Eigen::Index>(slave_msg_.position().size()) == joints)
        have_slave_ = true;
    }
    if (have_slave_ || std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!have_slave_) return false;
  kin::JointVector q(joints);
  for (Eigen::Index j = 0; j < joints; ++j) q[j] = slave_msg_.position()[static_cast<std::size_t>(j)];
  kin::forwardKinematics(slave_robot_.model, q, slave_data_);
  base_T_ee = slave_data_.base_T_ee();
  return true;
}

}  // namespace teleop::hostile
