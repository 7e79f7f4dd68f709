#include "teleop/transport/loopback_scope.hpp"

#include <memory>
#include <vector>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "teleop/transport/transport_error.hpp"

namespace teleop::transport {

namespace rtps = eprosima::fastdds::rtps;

void confineToLoopback(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& profile) {
  auto& transport = qos.transport();
  std::vector<std::shared_ptr<rtps::TransportDescriptorInterface>> confined;
  if (transport.use_builtin_transports) {
    confined.push_back(std::make_shared<rtps::SharedMemTransportDescriptor>());
    auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList = {"127.0.0.1"};
    confined.push_back(udp);
    transport.use_builtin_transports = false;
  }
  for (const auto& descriptor : transport.user_transports) {
    if (auto udp4 = std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(descriptor)) {
      auto copy = std::make_shared<rtps::UDPv4TransportDescriptor>(*udp4);
      copy->interfaceWhiteList = {"127.0.0.1"};
      confined.push_back(copy);
    } else if (auto udp6 = std::dynamic_pointer_cast<rtps::UDPv6TransportDescriptor>(descriptor)) {
      auto copy = std::make_shared<rtps::UDPv6TransportDescriptor>(*udp6);
      copy->interfaceWhiteList = {"::1"};
      confined.push_back(copy);
    } else if (std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(descriptor)) {
      confined.push_back(descriptor);
    } else {
      throw TransportError("participant profile '" + profile +
                           "' has a transport that cannot be confined to this host (only UDPv4, UDPv6 and shared "
                           "memory can): an open deployment reachable beyond this host must say "
                           "'transport.open_scope: network' (docs/security.md)");
    }
  }
  transport.user_transports = std::move(confined);
}

void applyOpenScope(eprosima::fastdds::dds::DomainParticipantQos& qos, const TransportConfig& config) {
  if (!config.security.enabled && !config.open_network) confineToLoopback(qos, config.participant_profile);
}

}  // namespace teleop::transport
