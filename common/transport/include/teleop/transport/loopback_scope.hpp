#pragma once
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "teleop/transport/transport_config.hpp"

namespace teleop::transport {

/// Confines a participant to this host, the scope of an open deployment unless it says
/// `open_scope: network` (docs/security.md, "Open deployments"): every UDPv4 transport of the
/// profile is replaced by a copy bound to the loopback interface (whitelist 127.0.0.1), every
/// UDPv6 one by a copy bound to ::1, shared memory is kept (it never leaves the host), and the
/// builtin set (UDPv4 on every interface plus shared memory) becomes shared memory plus loopback
/// UDPv4. The profile's descriptors are copied, never changed (the profile registry shares them).
/// Throws TransportError naming `profile` for a transport that cannot be confined (TCP, or one
/// this layer does not know).
void confineToLoopback(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& profile);

/// The scope rule of an open deployment, for every participant built from `config` (stations,
/// tools, test attackers): without DDS Security and without `open_scope: network`, confined to
/// this host (confineToLoopback); otherwise the profile's transports as they are.
void applyOpenScope(eprosima::fastdds::dds::DomainParticipantQos& qos, const TransportConfig& config);

}  // namespace teleop::transport
