#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace teleop::transport {

/// Who wrote a received sample and when it arrived: the DDS writer GUID (from SampleInfo, set
/// by the middleware, not by the sender's payload) and the monotonic arrival time. Stations pin
/// a single-writer stream to one writer with it; the recorder writes it next to each sample.
struct SampleOrigin {
  std::array<std::uint8_t, 16> writer_guid{};  ///< 12-byte GUID prefix + 4-byte entity id
  std::uint64_t writer_sequence = 0;           ///< the writer's RTPS sequence number of the sample
  std::int64_t arrival_mono_ns = 0;            ///< steady clock when the listener took the sample
};

/// "01.0f.a2....|00.00.01.03": prefix and entity id in hex, as Fast DDS prints GUIDs.
std::string toString(const std::array<std::uint8_t, 16>& guid);

}  // namespace teleop::transport
