#pragma once
// What every network-decoder harness shares: the fuzz input is the serialized payload of one
// DDS sample (4-byte encapsulation header, then CDR), decoded by the generated
// XPubSubType::deserialize as a Fast DDS DataReader does on take(), then checked as the
// Subscriber and the stations check it.
#include <fastdds/rtps/common/SerializedPayload.h>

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

/// Deserializes `data` into `sample`. False when the payload is refused.
///
/// Known issue K1 (tests/fuzz/README.md): Fast CDR throws BadParamException from
/// read_encapsulation() for an unknown encapsulation kind, and the generated deserialize()
/// catches only NotEnoughMemoryException, so the exception leaves DataReader::take(). Built with
/// TELEOP_FUZZ_TOLERATE_KNOWN_ISSUES the harness counts it as a refusal (so the fuzzer can look
/// beyond it); without, it is reported as the crash it is.
template <typename PubSubType, typename Sample>
bool decodePayload(const std::uint8_t* data, std::size_t size, Sample& sample) {
  if (size == 0 || size > 1u << 20) return false;
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
#ifdef TELEOP_FUZZ_TOLERATE_KNOWN_ISSUES
  try {
    return type.deserialize(&payload, &sample);
  } catch (const std::exception&) {
    return false;
  }
#else
  return type.deserialize(&payload, &sample);
#endif
}

/// The raw value of an IDL enum field, read without loading an out-of-range enum (which is
/// undefined behaviour and what UBSan would report in the station instead).
template <typename Enum>
std::uint32_t rawEnum(const Enum& value) {
  static_assert(sizeof(Enum) == sizeof(std::uint32_t));
  std::uint32_t raw = 0;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

/// Known issue K2 (tests/fuzz/README.md): the generated deserialize() casts any 32-bit value to
/// the IDL enum and transport::fitsBounds() does not look at enums, so a sample with kind 1000
/// reaches the stations' switch statements. Returns whether the harness may go on with it.
inline bool enumInRange(std::uint32_t raw, std::uint32_t last, const char* field) {
  if (raw <= last) return true;
#ifdef TELEOP_FUZZ_TOLERATE_KNOWN_ISSUES
  (void)field;
  return false;
#else
  findingAbort(std::string("fitsBounds accepted ") + field + " = " + std::to_string(raw));
#endif
}

inline bool isFinite(double value) { return value - value == 0.0; }

}  // namespace teleop::fuzz
