#include "teleop/transport/security_properties.hpp"

#include <filesystem>
#include <string>

#include "teleop/transport/utc_time_zone.hpp"

namespace teleop::transport {

void addSecurityProperties(eprosima::fastdds::dds::DomainParticipantQos& qos,
                           const SecurityConfig& security) {
  useUtcTimeZone();  // before Fast DDS parses any permissions' validity (utc_time_zone.hpp)
  const auto uri = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).string();
  };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(security.identity_ca));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(security.certificate));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(security.private_key));
  // The identity CA's CRL: Fast DDS 2.9.1 (PKIDH.cpp, validate_local_identity) loads it once into
  // the participant's certificate store and then verifies its own certificate and every peer's
  // in the handshake with X509_V_FLAG_CRL_CHECK: a revoked peer fails authentication, and an
  // expired CRL or one not issued by the identity CA fails every verification.
  if (!security.identity_crl.empty()) {
    properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(security.identity_crl));
  }
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                          uri(security.permissions_ca));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(security.governance));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(security.permissions));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace teleop::transport
