#pragma once
#include "teleop/config/deployment_config.hpp"
#include "teleop/station/transport_overrides.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::station {

/// The `transport` section of a deployment file: domain_id, profiles_file (relative to the
/// deployment file), participant_profile, topic_prefix, security, then the command-line overrides.
/// `station_name` is who this process is (a station's --name; "console" for teleopctl,
/// "observer" for a recorder): it names the Status partition and, in a secured deployment, picks
/// the certificate, key and permissions ({name} in the file names of transport.security).
/// Throws config::ConfigError (a secured deployment without an identity for station_name too).
transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides = {},
                                               const std::string& station_name = {});

}  // namespace teleop::station
