#pragma once
#include <exception>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace teleop::transport {

/// The generated Fast DDS type support with a deserialize() that never throws. Fast CDR throws
/// BadParamException from read_encapsulation() for an unknown encapsulation kind, and the code
/// fastddsgen 2.3 generates catches only NotEnoughMemoryException: one crafted DATA submessage
/// from any participant would otherwise end the station on a Fast DDS reception thread
/// (std::terminate). A sample that fails to decode is refused, as a malformed one is.
template <class Generated>
class SafePubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (...) {
      return false;
    }
  }
};

}  // namespace teleop::transport
