// teleop-master: the master station. Publishes the master arm's JointState at a fixed rate from a
// driver: sim (the seed's autonomous mode: a scenario trajectory through the constrained WAM IK)
// or replay (a recorded CSV).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <filesystem>

#include "master_station.hpp"
#include "replay_master_driver.hpp"
#include "sim_master_driver.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/station/station_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-master: master station (driver -> master JointState)"};
  teleop::station::StationOptions options;
  teleop::station::addStationOptions(app, options, "master");
  std::string scenario_file;
  std::string log_dir;
  bool exit_at_end = false;
  app.add_option("--scenario", scenario_file, "scenario file (trajectory and constraint) for the sim driver")
      ->check(CLI::ExistingFile);
  app.add_flag("--exit-at-end", exit_at_end, "exit once the sim or replay driver has played everything");
  app.add_option("--log-dir", log_dir,
                 "sim driver: write master_desired.csv (desired/actual EE, constraints) here");
  return teleop::station::runStation(
      app, argc, argv, "master", options, [&](const auto& deployment, const auto& transport) {
        teleop::station::useRealtime(deployment.master.realtime, "master");
        const auto robot = teleop::config::loadRobotConfig(deployment.master_robot_file);
        std::unique_ptr<teleop::master::MasterDriver> driver;
        teleop::master::SimMasterDriver* sim = nullptr;
        if (deployment.master.driver == "sim") {
          if (scenario_file.empty()) throw std::invalid_argument("the sim driver needs --scenario FILE");
          const auto scenario = teleop::config::loadScenario(scenario_file);
          const auto params = teleop::config::applyScenario(
              scenario, teleop::config::loadMasterIkParams(deployment.master.constraints_file));
          auto sim_driver = std::make_unique<teleop::master::SimMasterDriver>(
              robot.model, teleop::config::masterStartOf(scenario, robot), params, scenario);
          sim = sim_driver.get();
          driver = std::move(sim_driver);
          spdlog::info("master: scenario '{}' ({} s), constraint {}", scenario.name, scenario.totalDuration(),
                       teleop::ik::toString(scenario.constraint));
        } else {
          auto replay = std::make_unique<teleop::master::ReplayMasterDriver>(deployment.master.replay_file,
                                                                             robot.model);
          spdlog::info("master: replaying {} samples from {}", replay->rowCount(),
                       deployment.master.replay_file);
          driver = std::move(replay);
        }
        teleop::master::MasterStation station(deployment.master, robot, std::move(driver), transport, options.name,
                                              options.state_dir, exit_at_end);
        const int code = station.run();
        if (sim != nullptr && !log_dir.empty()) {
          std::filesystem::create_directories(log_dir);
          sim->writeLog((std::filesystem::path(log_dir) / "master_desired.csv").string());
        }
        return code;
      });
}
