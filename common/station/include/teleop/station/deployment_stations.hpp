#pragma once
#include <string>
#include <vector>

#include "teleop/config/deployment_config.hpp"

namespace teleop::station {

/// The stations of a deployment, by the names they report in Status: the master station, the
/// mapper and the slave the mapper commands (`mapper.slave_name`), as teleop-launch and the
/// systemd units start them. teleopctl waits for each of them to confirm an e-stop.
std::vector<std::string> deploymentStations(const config::DeploymentConfig& deployment);

/// The deployment file a tool uses without --config: $TELEOP_DEPLOYMENT, else
/// config/deployments/local.yaml of the source tree the executable was built in (bin/../..), else
/// share/teleop/config/deployments/local.yaml beside an installed executable (bin/..). Throws
/// std::runtime_error saying what was tried when none exists.
std::string defaultDeploymentFile();

}  // namespace teleop::station
