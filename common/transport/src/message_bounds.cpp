#include "teleop/transport/message_bounds.hpp"

#include <cstdint>
#include <cstring>

namespace teleop::transport {
namespace {

// The raw value of an IDL enum field: the generated decoder stores any 32-bit value in it, and
// loading an enum outside its enumerators is undefined behaviour, so read the bytes.
template <class Enum>
std::uint32_t rawValue(const Enum& value) {
  static_assert(sizeof(Enum) == sizeof(std::uint32_t));
  std::uint32_t raw = 0;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

}  // namespace

bool fitsBounds(const msg::JointState& sample) {
  return sample.position().size() <= msg::MAX_JOINTS &&
         sample.velocity().size() <= msg::MAX_JOINTS;
}

bool fitsBounds(const msg::CartesianCommand& /*sample*/) { return true; }

bool fitsBounds(const msg::OperatorCommand& sample) {
  return rawValue(sample.kind()) <= static_cast<std::uint32_t>(msg::OPERATOR_SET_SCALE);
}

bool fitsBounds(const msg::StationStatus& sample) {
  return rawValue(sample.state()) <= static_cast<std::uint32_t>(msg::STATION_FAULT) &&
         rawValue(sample.solver_status()) <= static_cast<std::uint32_t>(msg::SOLVER_AT_JOINT_LIMIT);
}

}  // namespace teleop::transport
