#pragma once
#include <cstdint>

#include "teleop/transport/security_config.hpp"

namespace teleop::transport {

/// Checks a participant's DDS Security files before Fast DDS sees them, because Fast DDS reports
/// every problem with them only as "cannot create participant". In order: each file exists and is
/// readable; the private key is not accessible by group or others; the CA and identity
/// certificates parse and are inside their validity dates; the identity certificate was issued
/// by the identity CA; the key matches the certificate; the governance and permissions are
/// S/MIME documents signed by the permissions CA (as Fast DDS verifies them); the governance
/// covers `domain_id`; the permissions hold a grant for the certificate's subject (RFC 2253),
/// valid now, whose allow rule covers `domain_id`.
///
/// Throws TransportError naming the file and the problem at the first failure. Set-up only.
void checkCredentials(const SecurityConfig& security, std::uint32_t domain_id);

}  // namespace teleop::transport
