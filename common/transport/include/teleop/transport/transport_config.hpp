#pragma once
#include <cstdint>
#include <string>

#include "teleop/transport/impairment_params.hpp"
#include "teleop/transport/participant_defaults.hpp"
#include "teleop/transport/security_config.hpp"

namespace teleop::transport {

/// Where and how a process joins the DDS data space. Plain data; validated when a Participant is
/// built from it.
///
/// Two deployments on one machine or network stay apart when either domain_id or topic_prefix
/// differs: a different domain separates discovery and ports, a different prefix separates the
/// topic names inside one domain (see docs/transport.md).
struct TransportConfig {
  /// DDS domain id, 0..232 (the largest id the default RTPS port mapping supports).
  std::uint32_t domain_id = 0;
  /// Path of the Fast DDS XML file of the participant profiles: transports and discovery, what
  /// differs between deployments (normally config/dds/profiles.xml). Required.
  std::string profiles_file;
  /// Name of the <participant> profile in profiles_file to create the participant from.
  std::string participant_profile = kDefaultParticipantProfile;
  /// First part of every topic name: "<topic_prefix>/master/joint_state" etc. Letters, digits,
  /// '_' and '/' only; no leading, trailing or doubled '/'.
  std::string topic_prefix = kDefaultTopicPrefix;
  /// Network impairment of everything this participant sends (off by default). When enabled,
  /// the participant uses only UDPv4 wrapped in an ImpairmentTransport (docs/impairment.md).
  ImpairmentParams impairment;
  /// Name of the station this participant belongs to: its Status samples go to the DDS
  /// partition of this name, which the permissions of a secured deployment bind to its
  /// certificate (docs/security.md). Empty for participants that write no Status.
  std::string station_name;
  /// DDS Security credentials; disabled only in deployments that say `security: open`.
  SecurityConfig security;
  /// Path of the Fast DDS XML file of the topics' writer and reader profiles (the QoS of
  /// topics.hpp), the same in every deployment. Empty: qos.xml in the folder of profiles_file.
  /// (Last, so that positional initialisers of the fields above keep their meaning.)
  std::string qos_file;
  /// Without DDS Security (security disabled): false confines the participant to this host (its
  /// UDP transports bound to the loopback interface, shared memory as it is, nothing else); true
  /// keeps the profile's transports as they are (the deployment said `open_scope: network`).
  bool open_network = false;
};

/// The QoS file a participant of `config` loads: config.qos_file, or qos.xml next to
/// config.profiles_file.
std::string qosFile(const TransportConfig& config);

/// Loads config.profiles_file and qosFile(config) into Fast DDS's profile registry (what a
/// Participant does first; for code that creates DDS entities itself). Throws TransportError
/// naming the file that is missing or not a valid Fast DDS XML file.
void loadProfiles(const TransportConfig& config);

}  // namespace teleop::transport
