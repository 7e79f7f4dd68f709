#pragma once
#include <functional>
#include <string>

#include "teleop/config/deployment_config.hpp"
#include "teleop/process/transport_overrides.hpp"
#include "teleop/transport/transport_config.hpp"

namespace CLI {
class App;
}

namespace teleop::station {

/// What every station's command line has: --config DEPLOYMENT, --name, --state-dir, and the
/// transport overrides (--domain-id, --topic-prefix, --participant-profile).
struct StationOptions {
  std::string deployment_file;
  std::string name;
  std::string state_dir;  ///< where the station keeps what must survive a restart (its e-stop)
  process::TransportOverrides overrides;
};

/// Adds the common options to a station's command line; `default_name` is the station's name.
void addStationOptions(CLI::App& app, StationOptions& options, const std::string& default_name);

/// The common main of a station: parses the command line (usage errors exit 2, --help 0), sets
/// up logging as `process` and the SIGINT/SIGTERM handler, loads the deployment, then runs
/// `body(deployment, transport)` and returns its exit code. Any set-up exception is logged as one
/// "start-up failed: ..." line and gives exit code 1.
/// Applies the station's real-time settings (process::applyRealtime), first thing in a station's body:
/// logs what it applied, and each setting it could not as a warning. Set-up only.
void useRealtime(const config::RealtimeSettings& settings, const std::string& process);

int runStation(
    CLI::App& app, int argc, char** argv, const std::string& process, const StationOptions& options,
    const std::function<int(const config::DeploymentConfig&, const transport::TransportConfig&)>& body);

}  // namespace teleop::station
