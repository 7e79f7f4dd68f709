#include "teleop/mapping/mapping_status.hpp"

namespace teleop::mapping {

const char* toString(MappingStatus status) {
  switch (status) {
    case MappingStatus::kDisengaged:
      return "disengaged: clutch open, slave held";
    case MappingStatus::kEngaged:
      return "engaged: slave follows the master";
    case MappingStatus::kRejectedNonFinitePose:
      return "rejected: pose has a non-finite entry";
    case MappingStatus::kRejectedInvalidRotation:
      return "rejected: pose rotation is not orthonormal";
    case MappingStatus::kRejectedNonPositiveDt:
      return "rejected: sample time not finite or not after the last accepted sample";
  }
  return "unknown mapping status";
}

}  // namespace teleop::mapping
