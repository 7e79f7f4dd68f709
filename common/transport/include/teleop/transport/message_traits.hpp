#pragma once
#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/msg/StationStatusPubSubTypes.h"
#include "teleop/msg/WrenchPubSubTypes.h"
#include "teleop/transport/safe_pub_sub_type.hpp"

namespace teleop::transport {

/// Maps a generated message type to its Fast DDS type support (the generated one, made safe).
template <class T>
struct MessageTraits;

template <>
struct MessageTraits<msg::JointState> {
  using PubSubType = SafePubSubType<msg::JointStatePubSubType>;
};
template <>
struct MessageTraits<msg::CartesianCommand> {
  using PubSubType = SafePubSubType<msg::CartesianCommandPubSubType>;
};
template <>
struct MessageTraits<msg::OperatorCommand> {
  using PubSubType = SafePubSubType<msg::OperatorCommandPubSubType>;
};
template <>
struct MessageTraits<msg::StationStatus> {
  using PubSubType = SafePubSubType<msg::StationStatusPubSubType>;
};
template <>
struct MessageTraits<msg::Wrench> {
  using PubSubType = SafePubSubType<msg::WrenchPubSubType>;
};

}  // namespace teleop::transport
