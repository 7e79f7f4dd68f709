#include "teleop/process/transport_config_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "teleop/config/config_error.hpp"

namespace teleop::process {
namespace {

// The rules across keys live in ImpairmentParams::validate(); its message gets the section's
// file, line and key.
transport::ImpairmentParams checkedImpairment(const config::TransportSettings& t) {
  try {
    t.impairment.validate();
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(t.impairment_where + e.what());
  }
  return t.impairment;
}

std::string replaceName(std::string pattern, const std::string& name) {
  for (size_t at = pattern.find("{name}"); at != std::string::npos;
       at = pattern.find("{name}", at + name.size())) {
    pattern.replace(at, 6, name);
  }
  return pattern;
}

transport::SecurityConfig toSecurity(const config::SecuritySettings& s, const TransportOverrides& overrides,
                                     const std::string& station_name) {
  if (s.open) return {};
  transport::SecurityConfig security;
  security.enabled = true;
  security.identity = station_name;
  // Without a station name the section is only validated; the participant then refuses to start.
  if (!station_name.empty() &&
      std::find(s.identities.begin(), s.identities.end(), station_name) == s.identities.end()) {
    throw config::ConfigError(s.identities_where + "no identity for station name '" + station_name +
                              "' (expected an entry '" + station_name +
                              ": ROLE', and a PKI made with it (deploy/security/make_pki.sh))");
  }
  // Where the PKI is: --pki-dir, else $TELEOP_PKI_DIR, else pki_dir relative to the deployment file.
  std::string pki_dir;
  if (overrides.pki_dir) {
    pki_dir = *overrides.pki_dir;
  } else if (const char* env = std::getenv("TELEOP_PKI_DIR"); env != nullptr && *env != '\0') {
    pki_dir = env;
  } else if (!s.pki_dir.empty()) {
    pki_dir = s.pki_dir;
  } else {
    throw config::ConfigError(s.pki_dir_missing);
  }
  auto file = [&](const std::string& pattern) {
    const std::filesystem::path relative = replaceName(pattern, station_name);
    return (relative.is_absolute() ? relative : std::filesystem::path(pki_dir) / relative)
        .lexically_normal()
        .string();
  };
  security.identity_ca = file(s.identity_ca);
  security.permissions_ca = file(s.permissions_ca);
  security.governance = file(s.governance);
  security.certificate = file(s.certificate);
  security.private_key = file(s.private_key);
  security.permissions = file(s.permissions);
  security.identity_crl = file(s.identity_crl);
  security.pki_dir = std::filesystem::path(pki_dir).lexically_normal().string();
  security.protection = s.protection;
  security.allow_shared_ca = s.allow_shared_ca;
  return security;
}

}  // namespace

transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides,
                                               const std::string& station_name) {
  const config::TransportSettings& settings = deployment.transport;
  transport::TransportConfig transport;
  transport.domain_id = static_cast<std::uint32_t>(settings.domain_id);
  transport.profiles_file = settings.profiles_file;
  transport.qos_file = settings.qos_file;
  transport.participant_profile = settings.participant_profile;
  transport.topic_prefix = settings.topic_prefix;
  transport.impairment = checkedImpairment(settings);
  if (overrides.domain_id) transport.domain_id = static_cast<std::uint32_t>(*overrides.domain_id);
  if (overrides.topic_prefix) transport.topic_prefix = *overrides.topic_prefix;
  if (overrides.participant_profile) transport.participant_profile = *overrides.participant_profile;
  transport.station_name = station_name;
  transport.security = toSecurity(settings.security, overrides, station_name);
  transport.open_network = settings.open_scope == "network";
  return transport;
}

}  // namespace teleop::process
