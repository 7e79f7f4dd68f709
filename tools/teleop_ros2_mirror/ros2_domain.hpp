#pragma once
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>

#include "zero_padded_pub_sub_type.hpp"

namespace teleop::ros2_mirror {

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

 private:
  eprosima::fastdds::dds::DataWriter* createWriter(const std::string& topic_name,
                                                   eprosima::fastdds::dds::TypeSupport type,
                                                   Ros2Durability durability);

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
};

}  // namespace teleop::ros2_mirror
