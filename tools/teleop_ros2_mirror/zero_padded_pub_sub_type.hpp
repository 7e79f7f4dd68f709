#pragma once
#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <cstring>

namespace teleop::ros2_mirror {

/// A generated type support whose payloads have zeroed padding: Fast CDR skips alignment bytes
/// without writing them, so they would carry whatever the payload buffer held before (memory of
/// this process, on an open network) and two encodings of one message would differ. Zeroes the
/// sample's serialized size, not the buffer's capacity.
template <class Generated>
class ZeroPaddedPubSubType : public Generated {
 public:
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const std::uint32_t size =
        std::min<std::uint32_t>(payload->max_size, this->getSerializedSizeProvider(data)());
    std::memset(payload->data, 0, size);
    return Generated::serialize(data, payload);
  }
};

}  // namespace teleop::ros2_mirror
