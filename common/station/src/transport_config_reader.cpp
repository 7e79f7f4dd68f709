#include "teleop/station/transport_config_reader.hpp"

#include <filesystem>

namespace teleop::station {

transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides) {
  const config::ConfigNode node = deployment.root["transport"];
  node.allowOnlyKeys({"domain_id", "profiles_file", "participant_profile", "topic_prefix"});
  transport::TransportConfig transport;
  transport.domain_id = static_cast<std::uint32_t>(node["domain_id"].asInt(0, 232));
  const config::ConfigNode profiles = node["profiles_file"];
  transport.profiles_file = config::resolvePath(deployment.path, profiles.asString());
  if (!std::filesystem::is_regular_file(transport.profiles_file)) {
    profiles.fail("file '" + transport.profiles_file + "' does not exist", "a Fast DDS XML profiles file");
  }
  transport.participant_profile = node.getString("participant_profile", transport.participant_profile);
  transport.topic_prefix = node.getString("topic_prefix", transport.topic_prefix);
  if (overrides.domain_id) transport.domain_id = static_cast<std::uint32_t>(*overrides.domain_id);
  if (overrides.topic_prefix) transport.topic_prefix = *overrides.topic_prefix;
  if (overrides.participant_profile) transport.participant_profile = *overrides.participant_profile;
  return transport;
}

}  // namespace teleop::station
