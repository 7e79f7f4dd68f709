// teleop-mapper: Cartesian space position mapping between the master and slave stations.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "mapper_node.hpp"
#include "teleop/station/logging.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/station/transport_config_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-mapper: master JointState -> FK, twist, scale C, indexing -> slave CartesianCommand"};
  std::string deployment_file;
  std::string name = "mapper";
  app.add_option("--config", deployment_file, "deployment file, e.g. config/deployments/local.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--name", name, "station name in Status and operator commands")->capture_default_str();
  teleop::station::TransportOverrides overrides;
  teleop::station::addTransportOptions(app, overrides);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  teleop::station::initLogging("mapper");
  teleop::station::ShutdownSignal::install();
  try {
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    teleop::mapper::MapperNode node(deployment, deployment.mapper,
                                    teleop::station::readTransportConfig(deployment, overrides), name);
    return node.run();
  } catch (const std::exception& e) {
    spdlog::error("start-up failed: {}", e.what());
    return 1;
  }
}
