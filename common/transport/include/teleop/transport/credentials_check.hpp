#pragma once
#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

#include "teleop/transport/security_config.hpp"

namespace teleop::transport {

/// Checks a participant's DDS Security files before Fast DDS sees them, because Fast DDS reports
/// every problem with them only as "cannot create participant". In order: each file exists and is
/// readable (the identity CRL too: a secured station needs one); the private key is not
/// accessible by group or others; the CA certificates parse and are inside their validity dates;
/// the identity CA and the permissions CA are not one CA (same key) unless
/// security.allow_shared_ca; no file in the station's PKI folders is a readable private key of
/// either CA; the identity certificate parses, is valid now and was issued by the identity CA;
/// the CRL was issued and signed by the identity CA, is inside its update dates and does not list
/// the certificate; the key matches the certificate; the governance and permissions are S/MIME
/// documents signed by the permissions CA (as Fast DDS verifies them); the governance's rule for
/// `domain_id` protects at least what security.protection requires (checkGovernanceRules) for
/// every one of `topic_names`; the permissions hold a grant for the certificate's subject
/// (RFC 2253), valid now as Fast DDS reads the dates (permissionsTime), covering `domain_id`.
///
/// Makes the process's time zone UTC first (useUtcTimeZone). Throws TransportError naming the
/// file, what was found and what was expected at the first failure. Set-up only.
void checkCredentials(const SecurityConfig& security, std::uint32_t domain_id,
                      const std::vector<std::string>& topic_names);

/// Checks the governance XML `content` (already verified; `path` for messages): the first
/// domain_rule covering `domain_id` (the one Fast DDS 2.9.1 applies) must not allow
/// unauthenticated participants, must enable join access control, and must protect RTPS
/// messages, discovery and liveliness at least as `protection` ("encrypt" or "sign") requires;
/// the first topic_rule matching each of `topic_names` (fnmatch, as Fast DDS) must enable
/// discovery and liveliness protection and read and write access control, and protect metadata
/// and data at least as required. Throws TransportError naming the rule, the value found and the
/// value expected.
void checkGovernanceRules(const std::string& path, const std::string& content, std::uint32_t domain_id,
                          const std::string& protection, const std::vector<std::string>& topic_names);

/// A permissions <validity> date ("2026-12-24T10:00:00", UTC) as Fast DDS 2.9.1 reads it
/// (std::get_time, then std::mktime), after making the process's time zone UTC; -1 if it does
/// not parse.
std::time_t permissionsTime(const std::string& text);

}  // namespace teleop::transport
