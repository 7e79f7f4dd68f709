#include "teleop/transport/message_bounds.hpp"

namespace teleop::transport {

bool fitsBounds(const msg::JointState& sample) {
  return sample.position().size() <= msg::MAX_JOINTS &&
         sample.velocity().size() <= msg::MAX_JOINTS;
}

bool fitsBounds(const msg::CartesianCommand& /*sample*/) { return true; }

bool fitsBounds(const msg::OperatorCommand& sample) {
  return rawEnumValue(sample.kind()) <= static_cast<std::uint32_t>(msg::OPERATOR_SET_SCALE);
}

bool fitsBounds(const msg::StationStatus& sample) {
  return rawEnumValue(sample.state()) <= static_cast<std::uint32_t>(msg::STATION_FAULT) &&
         rawEnumValue(sample.solver_status()) <= static_cast<std::uint32_t>(msg::SOLVER_AT_JOINT_LIMIT) &&
         rawEnumValue(sample.command_result()) <= static_cast<std::uint32_t>(msg::COMMAND_REFUSED);
}

}  // namespace teleop::transport
