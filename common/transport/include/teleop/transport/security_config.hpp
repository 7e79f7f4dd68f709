#pragma once
#include <string>

namespace teleop::transport {

/// DDS Security credentials of one participant (docs/security.md). Plain data: read from the
/// deployment's transport.security section, checked by checkCredentials() before the participant
/// is created, then handed to Fast DDS's builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC).
///
/// With enabled false the participant joins the domain open (no authentication, no access
/// control, no encryption): only deployments that say `security: open` do that.
struct SecurityConfig {
  bool enabled = false;
  /// Station name the credentials belong to (the certificate's CN, the Status partition).
  std::string identity;
  /// Paths (absolute, or relative to the working directory) of the PEM / S/MIME files.
  std::string identity_ca;     ///< CA that issued every participant's identity certificate
  std::string permissions_ca;  ///< CA that signed the governance and every permissions document
  std::string governance;      ///< signed governance document of the domain
  std::string certificate;     ///< this identity's X.509 certificate
  std::string private_key;     ///< its private key: mode 0600, never committed
  std::string permissions;     ///< signed permissions document granting this identity's topics
};

}  // namespace teleop::transport
