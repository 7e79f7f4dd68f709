#pragma once
#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/msg/StationStatusPubSubTypes.h"

namespace teleop::transport {

/// Maps a generated message type to its generated Fast DDS type support.
template <class T>
struct MessageTraits;

template <>
struct MessageTraits<msg::JointState> {
  using PubSubType = msg::JointStatePubSubType;
};
template <>
struct MessageTraits<msg::CartesianCommand> {
  using PubSubType = msg::CartesianCommandPubSubType;
};
template <>
struct MessageTraits<msg::OperatorCommand> {
  using PubSubType = msg::OperatorCommandPubSubType;
};
template <>
struct MessageTraits<msg::StationStatus> {
  using PubSubType = msg::StationStatusPubSubType;
};

}  // namespace teleop::transport
