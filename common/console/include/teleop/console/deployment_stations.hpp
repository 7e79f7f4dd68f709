#pragma once
#include <string>
#include <vector>

#include "teleop/config/deployment_config.hpp"
#include "teleop/console/silence_watch.hpp"

namespace teleop::console {

/// The stations of a deployment, by the names they report in Status: the master station, the
/// mapper and the slave the mapper commands (`mapper.slave_name`), as teleop-launch and the
/// systemd units start them. teleopctl waits for each of them to confirm an e-stop.
std::vector<std::string> deploymentStations(const config::DeploymentConfig& deployment);

/// The streams a tool that joins the deployment expects (viewer, recorder): every station's
/// Status and the master's and the slave's JointState, each silent after `silence_s` or three of
/// its periods (the deployment's rate_hz / status_rate_hz), whichever is longer.
std::vector<SilenceWatch::Stream> deploymentStreams(const config::DeploymentConfig& deployment,
                                                    double silence_s);

/// The deployment file a tool uses without --config: $TELEOP_DEPLOYMENT, else
/// config/deployments/local.yaml of the source tree the executable was built in (bin/../..), else
/// share/teleop/config/deployments/local.yaml beside an installed executable (bin/..). Throws
/// std::runtime_error saying what was tried when none exists.
std::string defaultDeploymentFile();

}  // namespace teleop::console
