#include "teleop/station/transport_config_reader.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace teleop::station {
namespace {

// transport.impairment (docs/impairment.md): delay, jitter, loss, duplication and reordering of
// every datagram this process sends. Off unless enabled.
transport::ImpairmentParams readImpairment(const config::ConfigNode& node) {
  node.allowOnlyKeys({"enabled", "delay_ms", "jitter_ms", "jitter_distribution", "loss_pct", "duplicate_pct",
                      "reorder_pct", "preserve_order", "seed", "queue_capacity"});
  transport::ImpairmentParams p;
  p.enabled = node.getBool("enabled", p.enabled);
  p.delay_ms = node.getDouble("delay_ms", p.delay_ms, 0.0, transport::ImpairmentParams::kMaxDelayMs);
  p.jitter_ms = node.getDouble("jitter_ms", p.jitter_ms, 0.0, transport::ImpairmentParams::kMaxDelayMs);
  if (node.has("jitter_distribution")) {
    const config::ConfigNode distribution = node["jitter_distribution"];
    const std::string name = distribution.asString();
    if (name != "uniform" && name != "normal") distribution.fail("unknown distribution '" + name + "'", "uniform or normal");
    p.jitter_distribution = transport::parseJitterDistribution(name);
  }
  p.loss_pct = node.getDouble("loss_pct", p.loss_pct, 0.0, 100.0);
  p.duplicate_pct = node.getDouble("duplicate_pct", p.duplicate_pct, 0.0, 100.0);
  p.reorder_pct = node.getDouble("reorder_pct", p.reorder_pct, 0.0, 100.0);
  p.preserve_order = node.getBool("preserve_order", p.preserve_order);
  p.seed = static_cast<std::uint32_t>(node.getInt("seed", static_cast<int>(p.seed), 0, 2147483647));
  p.queue_capacity = static_cast<std::uint32_t>(
      node.getInt("queue_capacity", static_cast<int>(p.queue_capacity), 1,
                  static_cast<int>(transport::ImpairmentParams::kMaxQueueCapacity)));
  try {
    p.validate();
  } catch (const std::exception& e) {
    node.fail(e.what());
  }
  return p;
}

std::string replaceName(std::string pattern, const std::string& name) {
  for (size_t at = pattern.find("{name}"); at != std::string::npos; at = pattern.find("{name}", at + name.size())) {
    pattern.replace(at, 6, name);
  }
  return pattern;
}

// transport.security (docs/security.md): either the word 'open' (no DDS Security: trusted networks
// only) or the PKI's location and file names. Deployments must say which: there is no default.
transport::SecurityConfig readSecurity(const config::DeploymentConfig& deployment, const config::ConfigNode& node,
                                       const TransportOverrides& overrides, const std::string& station_name) {
  if (!node.has("protection") && !node.has("pki_dir")) {
    std::string word;
    try {
      word = node.asString();
    } catch (const config::ConfigError&) {
      // a map without the required keys: reported below
    }
    if (word == "open") return {};
    if (!word.empty()) node.fail("'" + word + "'", "'open' or a map with protection, pki_dir, ... (docs/security.md)");
  }
  node.allowOnlyKeys({"protection", "pki_dir", "identity_ca", "permissions_ca", "governance", "certificate",
                      "private_key", "permissions", "domains", "identities"});
  const config::ConfigNode protection = node["protection"];
  if (protection.asString() != "encrypt" && protection.asString() != "sign") {
    protection.fail("'" + protection.asString() + "'", "encrypt or sign");
  }
  transport::SecurityConfig security;
  security.enabled = true;
  security.identity = station_name;
  // Without a station name the section is only validated; the participant then refuses to start.
  const config::ConfigNode identities = node["identities"];
  if (!station_name.empty() && !identities.has(station_name)) {
    identities.fail("no identity for station name '" + station_name + "'",
                    "an entry '" + station_name + ": ROLE', and a PKI made with it (deploy/security/make_pki.sh)");
  }
  // Where the PKI is: --pki-dir, else $TELEOP_PKI_DIR, else pki_dir relative to the deployment file.
  std::string pki_dir;
  if (overrides.pki_dir) {
    pki_dir = *overrides.pki_dir;
  } else if (const char* env = std::getenv("TELEOP_PKI_DIR"); env != nullptr && *env != '\0') {
    pki_dir = env;
  } else {
    pki_dir = config::resolvePath(deployment.path, node["pki_dir"].asString());
  }
  auto file = [&](const char* key, const char* fallback) {
    const std::filesystem::path relative = replaceName(node.getString(key, fallback), station_name);
    return (relative.is_absolute() ? relative : std::filesystem::path(pki_dir) / relative).lexically_normal().string();
  };
  security.identity_ca = file("identity_ca", "identity_ca.pem");
  security.permissions_ca = file("permissions_ca", "permissions_ca.pem");
  security.governance = file("governance", "governance.p7s");
  security.certificate = file("certificate", "identities/{name}/cert.pem");
  security.private_key = file("private_key", "identities/{name}/key.pem");
  security.permissions = file("permissions", "identities/{name}/permissions.p7s");
  return security;
}

}  // namespace

transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides, const std::string& station_name) {
  const config::ConfigNode node = deployment.root["transport"];
  node.allowOnlyKeys({"domain_id", "profiles_file", "participant_profile", "topic_prefix", "impairment", "security"});
  transport::TransportConfig transport;
  transport.domain_id = static_cast<std::uint32_t>(node["domain_id"].asInt(0, 232));
  const config::ConfigNode profiles = node["profiles_file"];
  transport.profiles_file = config::resolvePath(deployment.path, profiles.asString());
  std::error_code error;  // a name too long for the file system is "does not exist", not an exception
  if (!std::filesystem::is_regular_file(transport.profiles_file, error)) {
    profiles.fail("file '" + transport.profiles_file + "' does not exist", "a Fast DDS XML profiles file");
  }
  transport.participant_profile = node.getString("participant_profile", transport.participant_profile);
  transport.topic_prefix = node.getString("topic_prefix", transport.topic_prefix);
  if (node.has("impairment")) transport.impairment = readImpairment(node["impairment"]);
  if (overrides.domain_id) transport.domain_id = static_cast<std::uint32_t>(*overrides.domain_id);
  if (overrides.topic_prefix) transport.topic_prefix = *overrides.topic_prefix;
  if (overrides.participant_profile) transport.participant_profile = *overrides.participant_profile;
  transport.station_name = station_name;
  transport.security = readSecurity(deployment, node["security"], overrides, station_name);
  return transport;
}

}  // namespace teleop::station
