#include "teleop/transport/message_bounds.hpp"

namespace teleop::transport {

bool fitsBounds(const msg::JointState& sample) {
  return sample.position().size() <= msg::MAX_JOINTS &&
         sample.velocity().size() <= msg::MAX_JOINTS;
}

bool fitsBounds(const msg::CartesianCommand& /*sample*/) { return true; }

bool fitsBounds(const msg::OperatorCommand& /*sample*/) { return true; }

bool fitsBounds(const msg::StationStatus& /*sample*/) { return true; }

}  // namespace teleop::transport
