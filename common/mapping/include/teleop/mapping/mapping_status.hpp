#pragma once

namespace teleop::mapping {

/// Outcome of one mapping cycle. Only kEngaged carries a command that moves the slave.
enum class MappingStatus {
  kDisengaged,              ///< clutch open: hold the slave, the master moves freely
  kEngaged,                 ///< target and twist follow the master
  kRejectedNonFinitePose,   ///< a pose had a NaN or infinite entry; sample ignored
  kRejectedInvalidRotation, ///< a pose's rotation block is not a rotation; sample ignored
  kRejectedNonPositiveDt,   ///< sample time not finite or not after the last accepted one
};

/// Short human-readable message for a status. Real-time safe (static strings).
const char* toString(MappingStatus status);

}  // namespace teleop::mapping
