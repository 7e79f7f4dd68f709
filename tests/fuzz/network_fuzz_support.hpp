#pragma once
// What every network-decoder harness shares: the fuzz input is the serialized payload of one
// DDS sample (4-byte encapsulation header, then CDR), decoded by the generated
// XPubSubType::deserialize as a Fast DDS DataReader does on take(), then checked as the
// Subscriber and the stations check it.
#include <fastdds/rtps/common/SerializedPayload.h>

#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/message_bounds.hpp"
#include "teleop/transport/safe_pub_sub_type.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace teleop::fuzz {

[[noreturn]] inline void findingAbort(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// A plausible wall-clock "now" of a station [ns] (2024) and its max sample age [ns].
constexpr std::int64_t kNowNs = 1'700'000'000'000'000'000;
constexpr std::int64_t kMaxAgeNs = 250'000'000;

/// Deserializes `data` into `sample` with the type support the stations use
/// (transport::SafePubSubType over the generated one). False when the payload is refused. An
/// exception escaping here is a finding: on a station it would leave DataReader::take() on a
/// Fast DDS reception thread (std::terminate).
template <typename PubSubType, typename Sample>
bool decodePayload(const std::uint8_t* data, std::size_t size, Sample& sample) {
  if (size == 0 || size > 1u << 20) return false;
  teleop::transport::SafePubSubType<PubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &sample);
}

/// A stream guard as a station runs it, that already accepted one ordinary sample of writer 1;
/// then judges the fuzzed stamps from writer `writer` (1: the same writer, 2: another one).
/// Checks what must hold whatever the stamps: an invalid payload is never accepted, a second
/// writer never, and the counters add up.
inline void fuzzGuard(std::uint64_t sequence, std::int64_t source_time_ns, std::int64_t publish_time_ns, bool valid,
                      std::uint8_t writer) {
  teleop::station::StreamGuard guard(teleop::station::StreamGuardParams{kMaxAgeNs, 50'000'000, 250'000'000});
  teleop::transport::SampleOrigin first;
  first.writer_guid.fill(1);
  first.arrival_mono_ns = 1'000'000'000;
  (void)guard.check({1000, kNowNs - 1'000'000, kNowNs - 1'000'000}, first, kNowNs - 500'000, true);
  teleop::transport::SampleOrigin origin;
  origin.writer_guid.fill(writer);
  origin.arrival_mono_ns = 1'000'500'000;
  const teleop::station::SampleVerdict verdict = guard.check({sequence, source_time_ns, publish_time_ns}, origin, kNowNs, valid);
  if (teleop::station::isAccepted(verdict) && !valid) findingAbort("guard accepted an invalid sample");
  if (teleop::station::isAccepted(verdict) && writer != 1) findingAbort("guard accepted a second writer");
  if (teleop::station::isAccepted(verdict) && (source_time_ns > publish_time_ns || publish_time_ns > kNowNs + 50'000'000)) {
    findingAbort("guard accepted inconsistent or future stamps");
  }
  const teleop::station::StreamCounters& c = guard.counters();
  if (c.received != c.accepted + c.rejected + c.stale + c.future + c.second_writer) {
    findingAbort("guard counters do not add up");
  }
}

/// The raw value of an IDL enum field (transport::rawEnumValue, as fitsBounds reads it).
template <typename Enum>
std::uint32_t rawEnum(const Enum& value) {
  return teleop::transport::rawEnumValue(value);
}

/// After transport::fitsBounds() an IDL enum field holds one of its enumerators (the generated
/// decoder stores any 32-bit value; the stations switch on these fields).
inline bool enumInRange(std::uint32_t raw, std::uint32_t last, const char* field) {
  if (raw <= last) return true;
  findingAbort(std::string("fitsBounds accepted ") + field + " = " + std::to_string(raw));
}

inline bool isFinite(double value) { return value - value == 0.0; }

}  // namespace teleop::fuzz
