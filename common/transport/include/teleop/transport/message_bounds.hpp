#pragma once
#include <cstdint>
#include <cstring>

#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"

namespace teleop::transport {

// Whether a message respects the bounds its IDL declares. fastddsgen 2.3 maps a bounded
// sequence<double, 12> to a plain std::vector and serializes it without checking the bound, so
// an oversized sequence is either sent as is (when the whole sample still fits the type's
// maximum size) or refused for lack of buffer, depending on the other fields. The Publisher and
// Subscriber check these instead. Bounded strings are fixed_string<N>, which already truncates
// on assignment, so only sequences and enums need a check. Real-time safe: no allocation.

/// The raw value of an IDL enum field, read as bytes: the generated decoder stores any 32-bit
/// value in it, and loading an enum outside its enumerators is undefined behaviour.
template <class Enum>
std::uint32_t rawEnumValue(const Enum& value) {
  static_assert(sizeof(Enum) == sizeof(std::uint32_t));
  std::uint32_t raw = 0;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

/// position and velocity hold at most msg::MAX_JOINTS values each.
bool fitsBounds(const msg::JointState& sample);
/// No sequences: always true.
bool fitsBounds(const msg::CartesianCommand& sample);
/// kind is one of the IDL's enumerators (the generated decoder accepts any 32-bit value).
bool fitsBounds(const msg::OperatorCommand& sample);
/// state and solver_status are IDL enumerators.
bool fitsBounds(const msg::StationStatus& sample);
/// No sequences: always true.
inline bool fitsBounds(const msg::Wrench& /*sample*/) { return true; }

}  // namespace teleop::transport
