// teleop-slave: the slave station. Follows CartesianCommands with the configured IK, drives the
// slave arm (sim driver: hydraulic-like lag and rate limits), publishes slave JointState and Status.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "slave_station.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/station/logging.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/station/transport_config_reader.hpp"
#include "teleop/transport/transport_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-slave: slave station (CartesianCommand -> IK -> slave driver -> JointState, Status)"};
  std::string deployment_file;
  std::string scenario_file;
  std::string name = "slave";
  app.add_option("--config", deployment_file, "deployment file, e.g. config/deployments/local.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scenario", scenario_file, "scenario file whose slave_ik section overrides the deployment's")
      ->check(CLI::ExistingFile);
  app.add_option("--name", name, "station name in Status and operator commands")->capture_default_str();
  teleop::station::TransportOverrides overrides;
  teleop::station::addTransportOptions(app, overrides);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  teleop::station::initLogging("slave");
  teleop::station::ShutdownSignal::install();
  try {
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    teleop::config::SlaveStationConfig slave_config = deployment.slave;
    if (!scenario_file.empty()) {
      const auto scenario = teleop::config::loadScenario(scenario_file);
      if (scenario.slave_ik) slave_config.ik = teleop::config::readSlaveIkParams(*scenario.slave_ik, slave_config.ik);
    }
    teleop::slave::SlaveStation station(deployment, slave_config,
                                        teleop::station::readTransportConfig(deployment, overrides), name);
    return station.run();
  } catch (const std::exception& e) {
    spdlog::error("start-up failed: {}", e.what());
    return 1;
  }
}
