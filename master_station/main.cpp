// teleop-master: the master station. Publishes the master arm's JointState at a fixed rate from a
// driver: sim (the seed's autonomous mode: a scenario trajectory through the constrained WAM IK)
// or replay (a recorded CSV).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "master_station.hpp"
#include "replay_master_driver.hpp"
#include "sim_master_driver.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/station/logging.hpp"
#include "teleop/station/shutdown_signal.hpp"
#include "teleop/station/transport_config_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-master: master station (driver -> master JointState)"};
  std::string deployment_file;
  std::string scenario_file;
  std::string name = "master";
  std::string log_dir;
  bool exit_at_end = false;
  app.add_option("--config", deployment_file, "deployment file, e.g. config/deployments/local.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scenario", scenario_file, "scenario file (trajectory and constraint) for the sim driver")
      ->check(CLI::ExistingFile);
  app.add_option("--name", name, "station name in Status and operator commands")->capture_default_str();
  teleop::station::TransportOverrides overrides;
  teleop::station::addTransportOptions(app, overrides);
  app.add_flag("--exit-at-end", exit_at_end, "exit once the sim or replay driver has played everything");
  app.add_option("--log-dir", log_dir, "sim driver: write master_desired.csv (desired/actual EE, constraints) here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  teleop::station::initLogging("master");
  teleop::station::ShutdownSignal::install();
  try {
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    const auto robot = teleop::config::loadRobotConfig(deployment.master_robot_file);
    std::unique_ptr<teleop::master::MasterDriver> driver;
    teleop::master::SimMasterDriver* sim = nullptr;
    if (deployment.master.driver == "sim") {
      if (scenario_file.empty()) throw std::invalid_argument("the sim driver needs --scenario FILE");
      const auto scenario = teleop::config::loadScenario(scenario_file);
      const auto params = teleop::config::applyScenario(
          scenario, teleop::config::loadMasterIkParams(deployment.master.constraints_file));
      auto sim_driver = std::make_unique<teleop::master::SimMasterDriver>(robot.model, robot.initial_q, params, scenario);
      sim = sim_driver.get();
      driver = std::move(sim_driver);
      spdlog::info("master: scenario '{}' ({} s), constraint {}", scenario.name, scenario.totalDuration(),
                   teleop::ik::toString(scenario.constraint));
    } else {
      auto replay = std::make_unique<teleop::master::ReplayMasterDriver>(deployment.master.replay_file,
                                                                          robot.model.jointCount());
      spdlog::info("master: replaying {} samples from {}", replay->rowCount(), deployment.master.replay_file);
      driver = std::move(replay);
    }
    teleop::master::MasterStation station(deployment, robot, std::move(driver),
                                          teleop::station::readTransportConfig(deployment, overrides), name, exit_at_end);
    const int code = station.run();
    if (sim != nullptr && !log_dir.empty()) {
      std::filesystem::create_directories(log_dir);
      sim->writeLog((std::filesystem::path(log_dir) / "master_desired.csv").string());
    }
    return code;
  } catch (const std::exception& e) {
    spdlog::error("start-up failed: {}", e.what());
    return 1;
  }
}
