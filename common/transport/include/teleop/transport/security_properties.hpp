#pragma once
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "teleop/transport/security_config.hpp"

namespace teleop::transport {

/// Adds the participant properties of Fast DDS 2.9.1's builtin DDS Security plugins (PKI-DH
/// authentication, Access-Permissions access control, AES-GCM-GMAC cryptography) for `security`'s
/// files, as file:// URIs, and the identity CRL when one is given. What is protected how is in the
/// signed governance, not here. Makes the process's time zone UTC first (useUtcTimeZone). Set-up only.
void addSecurityProperties(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityConfig& security);

}  // namespace teleop::transport
