#include "teleop/station/station_main.hpp"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <optional>

#include "teleop/process/command_line.hpp"
#include "teleop/process/logging.hpp"
#include "teleop/process/realtime.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/station/estop_latch.hpp"
#include "teleop/station/station_name.hpp"

namespace teleop::station {

void addStationOptions(CLI::App& app, StationOptions& options, const std::string& default_name) {
  options.name = default_name;
  teleop::process::addFileOption(app, "--config", options.deployment_file,
                                 "deployment file, e.g. config/deployments/local.yaml")
      ->required();
  app.add_option("--name", options.name,
                 "station name in Status and operator commands (1-32 characters: letters, digits, '_', '-')")
      ->capture_default_str()
      ->check([](const std::string& name) { return stationNameProblem(name); });
  options.state_dir = defaultStateDir();
  app.add_option("--state-dir", options.state_dir,
                 "directory for state that survives a restart (the e-stop latch); $TELEOP_STATE_DIR "
                 "overrides the default")
      ->capture_default_str();
  process::addTransportOptions(app, options.overrides);
}

void useRealtime(const config::RealtimeSettings& settings, const std::string& process) {
  const std::vector<std::string> warnings = process::applyRealtime(settings);
  for (const std::string& warning : warnings) spdlog::warn("{}: {}", process, warning);
  if (warnings.empty() && (settings.priority > 0 || !settings.cpus.empty() || settings.lock_memory)) {
    spdlog::info("{}: real-time settings applied (SCHED_FIFO priority {}, {} CPU(s) listed, memory {})",
                 process, settings.priority, settings.cpus.size(),
                 settings.lock_memory ? "locked" : "not locked");
  }
}

int runStation(
    CLI::App& app, int argc, char** argv, const std::string& process, const StationOptions& options,
    const std::function<int(const config::DeploymentConfig&, const transport::TransportConfig&)>& body) {
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  process::initLogging(process);
  // Every line logged before the station ends is written before it exits.
  struct FinishLogging {
    ~FinishLogging() { process::finishLogging(); }
  } finish_logging;
  process::ShutdownSignal::install();
  try {
    const config::DeploymentConfig deployment = config::loadDeployment(options.deployment_file);
    return body(deployment, process::readTransportConfig(deployment, options.overrides, options.name));
  } catch (const std::exception& e) {
    spdlog::error("start-up failed: {}", e.what());
    return 1;
  }
}

}  // namespace teleop::station
