#pragma once
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>

#include "ros2_msgs/Ros2StandardMessagesPubSubTypes.h"

namespace teleop::ros2_mirror {

/// A generated type support whose payloads have zeroed padding: Fast CDR skips alignment bytes
/// without writing them, so they would carry whatever the payload buffer held before (memory of
/// this process on an open network) and two encodings of one message would differ.
template <class Generated>
class ZeroPaddedPubSubType : public Generated {
 public:
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    std::memset(payload->data, 0, payload->max_size);
    return Generated::serialize(data, payload);
  }
};

/// What a ROS 2 subscriber of a topic expects of its writer.
enum class Ros2Durability {
  kVolatile,       ///< streams: reliable, volatile, keep last 10 (rclcpp's default QoS)
  kTransientLocal  ///< robot_description, tf_static: reliable, transient local, keep last 1 ("latched")
};

/// The mirror's side of the ROS 2 world: an open participant (no DDS Security, UDPv4 only, no
/// shared memory or data-sharing, so any Fast DDS or Cyclone DDS version of a ROS 2 install
/// joins) on its own domain, and its writers. Set-up throws std::runtime_error naming the entity.
class Ros2Domain {
 public:
  explicit Ros2Domain(int domain_id);
  ~Ros2Domain();
  Ros2Domain(const Ros2Domain&) = delete;
  Ros2Domain& operator=(const Ros2Domain&) = delete;

  /// A writer on DDS topic `topic_name` ("rt/..."), type T's ROS 2 name.
  template <class PubSubType>
  eprosima::fastdds::dds::DataWriter* createWriter(const std::string& topic_name, Ros2Durability durability) {
    return createWriter(
        topic_name, eprosima::fastdds::dds::TypeSupport(new ZeroPaddedPubSubType<PubSubType>()), durability);
  }

  /// Readers matched on every writer of this participant.
  int matchedReaders() const;

 private:
  eprosima::fastdds::dds::DataWriter* createWriter(const std::string& topic_name,
                                                   eprosima::fastdds::dds::TypeSupport type,
                                                   Ros2Durability durability);

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
};

}  // namespace teleop::ros2_mirror
