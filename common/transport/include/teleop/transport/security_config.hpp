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
  std::string identity_crl;    ///< the identity CA's certificate revocation list (PEM), required
  /// The PKI folder (the deployment's pki_dir, --pki-dir or $TELEOP_PKI_DIR): searched for CA
  /// private keys, which must not be there. Empty: only the folders of the files above.
  std::string pki_dir;
  /// What the governance must protect at least: "encrypt" or "sign" (transport.security.protection).
  std::string protection = "encrypt";
  /// Accept one CA as both identity CA and permissions CA (transport.security.allow_shared_ca).
  bool allow_shared_ca = false;
};

}  // namespace teleop::transport
