#include "teleop/transport/security_properties.hpp"

#include <filesystem>
#include <string>

namespace teleop::transport {

void addSecurityProperties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                           const SecurityConfig& security) {
  const auto uri = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).string();
  };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(security.identity_ca));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(security.certificate));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(security.private_key));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                          uri(security.permissions_ca));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(security.governance));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(security.permissions));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace teleop::transport
