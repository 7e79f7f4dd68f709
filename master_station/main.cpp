// teleop-master: the master station. Publishes the master arm's JointState at a fixed rate from a
// driver plugin (docs/drivers.md): sim (the seed's autonomous mode: a scenario trajectory through
// the constrained WAM IK), replay (a recorded CSV), or a master device's (driver: plugin).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "master_drivers.hpp"
#include "master_station.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/station/station_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-master: master station (driver -> master JointState)"};
  teleop::station::StationOptions options;
  teleop::station::addStationOptions(app, options, "master");
  teleop::master::MasterRun run;
  bool exit_at_end = false;
  teleop::process::addFileOption(app, "--scenario", run.scenario_file,
                                 "scenario file (trajectory and constraint) for the sim driver");
  app.add_flag("--exit-at-end", exit_at_end, "exit once the sim or replay driver has played everything");
  app.add_option("--log-dir", run.log_dir,
                 "sim driver: write master_desired.csv (desired/actual EE, constraints) here");
  return teleop::station::runStation(
      app, argc, argv, "master", options, [&](const auto& deployment, const auto& transport) {
        teleop::station::useRealtime(deployment.master.realtime, "master");
        const auto robot = teleop::config::loadRobotConfig(deployment.master_robot_file);
        teleop::config::MasterStationConfig master_config = deployment.master;
        master_config.force_feedback = deployment.force_feedback;
        auto driver = teleop::master::makeMasterDriver(master_config, robot, run);
        spdlog::info("master: driver plugin {}", driver->instance().plugin().describe());
        // The driver (and a sim driver's log) ends with the station.
        teleop::master::MasterStation station(master_config, robot, std::move(driver), transport, options.name,
                                              options.state_dir, exit_at_end);
        return station.run();
      });
}
