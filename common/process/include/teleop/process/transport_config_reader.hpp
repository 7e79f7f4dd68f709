#pragma once
#include "teleop/config/deployment_config.hpp"
#include "teleop/process/transport_overrides.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::process {

/// The transport settings of a deployment (parsed with the file by common/config) as the
/// transport layer's TransportConfig, with the command-line overrides applied.
/// `station_name` is who this process is (a station's --name; "console" for teleopctl,
/// "observer" for a recorder): it names the Status partition and, in a secured deployment, picks
/// the certificate, key and permissions ({name} in the file names of transport.security).
/// Throws config::ConfigError (a secured deployment without an identity for station_name too).
transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides = {},
                                               const std::string& station_name = {});

}  // namespace teleop::process
