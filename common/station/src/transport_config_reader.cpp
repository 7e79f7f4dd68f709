#include "teleop/station/transport_config_reader.hpp"

#include <filesystem>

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

}  // namespace

transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides) {
  const config::ConfigNode node = deployment.root["transport"];
  node.allowOnlyKeys({"domain_id", "profiles_file", "participant_profile", "topic_prefix", "impairment"});
  transport::TransportConfig transport;
  transport.domain_id = static_cast<std::uint32_t>(node["domain_id"].asInt(0, 232));
  const config::ConfigNode profiles = node["profiles_file"];
  transport.profiles_file = config::resolvePath(deployment.path, profiles.asString());
  if (!std::filesystem::is_regular_file(transport.profiles_file)) {
    profiles.fail("file '" + transport.profiles_file + "' does not exist", "a Fast DDS XML profiles file");
  }
  transport.participant_profile = node.getString("participant_profile", transport.participant_profile);
  transport.topic_prefix = node.getString("topic_prefix", transport.topic_prefix);
  if (node.has("impairment")) transport.impairment = readImpairment(node["impairment"]);
  if (overrides.domain_id) transport.domain_id = static_cast<std::uint32_t>(*overrides.domain_id);
  if (overrides.topic_prefix) transport.topic_prefix = *overrides.topic_prefix;
  if (overrides.participant_profile) transport.participant_profile = *overrides.participant_profile;
  return transport;
}

}  // namespace teleop::station
