#include "ros2_domain.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <memory>
#include <stdexcept>
#include <vector>

namespace teleop::ros2_mirror {

namespace dds = eprosima::fastdds::dds;

Ros2Domain::Ros2Domain(int domain_id) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name("teleop_ros2_mirror");
  // UDPv4 only: shared memory does not work across Fast DDS versions, nor with Cyclone DDS.
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  // As every ROS 2 participant says (rmw_dds_common): its security enclave.
  const std::string enclave = "enclave=/;";
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(domain_id), qos);
  if (participant_ == nullptr)
    throw std::runtime_error("cannot create the ROS 2 side's DDS participant on domain " +
                             std::to_string(domain_id));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (publisher_ == nullptr) throw std::runtime_error("cannot create the ROS 2 side's DDS publisher");
}

Ros2Domain::~Ros2Domain() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::DataWriter* Ros2Domain::createWriter(const std::string& topic_name, dds::TypeSupport type,
                                          Ros2Durability durability) {
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot register the type " + type_name);
  dds::Topic* topic = participant_->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create the topic " + topic_name);
  dds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  if (durability == Ros2Durability::kTransientLocal) {
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().depth = 1;
  } else {
    qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    qos.history().depth = 10;
  }
  // Unbounded strings and sequences: each payload as large as its sample (fastddsgen's maximum
  // size assumes 100 elements of 255 characters: 5 MB for a DiagnosticArray).
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  qos.data_sharing().off();
  // ROS 2 speaks XCDR1 (plain CDR).
  qos.representation().m_value.assign(1, dds::XCDR_DATA_REPRESENTATION);
  dds::DataWriter* writer = publisher_->create_datawriter(topic, qos);
  if (writer == nullptr) throw std::runtime_error("cannot create a DataWriter on " + topic_name);
  return writer;
}

}  // namespace teleop::ros2_mirror
