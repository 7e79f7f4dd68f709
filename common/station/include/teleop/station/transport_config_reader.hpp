#pragma once
#include "teleop/config/deployment_config.hpp"
#include "teleop/station/transport_overrides.hpp"
#include "teleop/transport/transport_config.hpp"

namespace teleop::station {

/// The `transport` section of a deployment file: domain_id, profiles_file (relative to the
/// deployment file), participant_profile, topic_prefix, then the command-line overrides.
/// Throws config::ConfigError.
transport::TransportConfig readTransportConfig(const config::DeploymentConfig& deployment,
                                               const TransportOverrides& overrides = {});

}  // namespace teleop::station
