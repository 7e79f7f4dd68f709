// teleop-slave: the slave station. Follows CartesianCommands with the configured IK, drives the
// slave arm (sim driver: hydraulic-like lag and rate limits), publishes slave JointState and Status.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "slave_drivers.hpp"
#include "slave_station.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/station/station_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-slave: slave station (CartesianCommand -> IK -> slave driver -> JointState, Status)"};
  teleop::station::StationOptions options;
  teleop::station::addStationOptions(app, options, "slave");
  std::string scenario_file;
  app.add_option("--scenario", scenario_file, "scenario file whose slave_ik and slave_driver override the deployment's")
      ->check(CLI::ExistingFile);
  return teleop::station::runStation(app, argc, argv, "slave", options, [&](const auto& deployment, const auto& transport) {
    teleop::station::useRealtime(deployment.slave.realtime, "slave");
    teleop::config::SlaveStationConfig slave_config = deployment.slave;
    if (!scenario_file.empty()) {
      const auto scenario = teleop::config::loadScenario(scenario_file);
      if (scenario.slave_ik) slave_config.ik = teleop::config::applySlaveIkOverrides(*scenario.slave_ik, slave_config.ik);
      // The experiment's own slave driver (e.g. the seed's kinematic simulation), so that running
      // the scenario alone runs it as intended.
      if (scenario.slave_driver && *scenario.slave_driver != slave_config.driver) {
        spdlog::info("slave: scenario '{}' runs the {} driver (the deployment says {})", scenario.name,
                     *scenario.slave_driver, slave_config.driver);
        slave_config.driver = *scenario.slave_driver;
      }
    }
    const auto robot = teleop::config::loadRobotConfig(deployment.slave_robot_file);
    auto driver = teleop::slave::makeSlaveDriver(slave_config, robot);
    spdlog::info("slave: driver plugin {}", driver->instance().plugin().describe());
    teleop::slave::SlaveStation station(slave_config, robot, std::move(driver), transport, options.name,
                                        options.state_dir);
    return station.run();
  });
}
