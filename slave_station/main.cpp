// teleop-slave: the slave station. Follows CartesianCommands with the configured IK, drives the
// slave arm (sim driver: hydraulic-like lag and rate limits), publishes slave JointState and Status.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "slave_drivers.hpp"
#include "slave_station.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/station/station_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-slave: slave station (CartesianCommand -> IK -> slave driver -> JointState, Status)"};
  teleop::station::StationOptions options;
  teleop::station::addStationOptions(app, options, "slave");
  std::string scenario_file;
  teleop::process::addFileOption(app, "--scenario", scenario_file,
                                 "scenario file whose slave_ik, slave_driver and slave_start_deg override the deployment's");
  return teleop::station::runStation(
      app, argc, argv, "slave", options, [&](const auto& deployment, const auto& transport) {
        teleop::station::useRealtime(deployment.slave.realtime, "slave");
        teleop::config::SlaveStationConfig slave_config = deployment.slave;
        slave_config.force_feedback = deployment.force_feedback;
        const auto robot = teleop::config::loadRobotConfig(deployment.slave_robot_file);
        if (!scenario_file.empty()) {
          const auto scenario = teleop::config::loadScenario(scenario_file);
          if (scenario.slave_ik)
            slave_config.ik = teleop::config::applySlaveIkOverrides(*scenario.slave_ik, slave_config.ik);
          // The experiment's own slave driver (e.g. the seed's kinematic simulation), so that running
          // the scenario alone runs it as intended.
          if (scenario.slave_driver && *scenario.slave_driver != slave_config.driver) {
            spdlog::info("slave: scenario '{}' runs the {} driver (the deployment says {})", scenario.name,
                         *scenario.slave_driver, slave_config.driver);
            slave_config.driver = *scenario.slave_driver;
          }
          // Where the experiment's simulated arm starts, checked against the robot here so that an
          // error names the scenario's key.
          if (const auto start = teleop::config::slaveStartOf(scenario, robot))
            slave_config.sim_start_q.assign(start->data(), start->data() + start->size());
          // The walls of the experiment's world are the simulation's: a real arm has its own.
          if (!scenario.contact.empty()) {
            if (slave_config.driver == "plugin") {
              throw teleop::config::ConfigError(scenario.contact_where + "the walls of a simulated "
                                                "world, but the slave drives a plugin (" +
                                                slave_config.driver_plugin + "): expected the sim or kinematic driver");
            }
            slave_config.sim_contact = scenario.contact;
            spdlog::info("slave: scenario '{}': {} wall(s) in the simulated arm's world", scenario.name,
                         scenario.contact.size());
          }
        }
        auto driver = teleop::slave::makeSlaveDriver(slave_config, robot);
        spdlog::info("slave: driver plugin {}", driver->plugin().describe());
        const teleop::driver::DriverThread* driver_thread = driver->thread();
        if (driver_thread) {
          spdlog::info("slave: the driver runs on its own thread at {} Hz (priority {})",
                       slave_config.driver_thread->rate_hz, slave_config.driver_thread->priority);
          for (const std::string& warning : driver_thread->warnings()) spdlog::warn("slave: {}", warning);
        }
        teleop::slave::SlaveStation station(slave_config, robot, std::move(driver), transport, options.name,
                                            options.state_dir);
        const int exit_code = station.run();
        if (driver_thread) {
          const teleop::driver::CycleTiming timing = driver_thread->timing();
          spdlog::info(
              "slave: driver thread: {} cycles, wake-up late p50 <= {} us, p99 <= {} us, max {:.1f} us, {} "
              "periods "
              "missed, {} set-points expired",
              timing.cycles, timing.percentileNs(0.5) / 1000, timing.percentileNs(0.99) / 1000,
              static_cast<double>(timing.lateness_max_ns) * 1e-3, timing.missed,
              driver_thread->expiredSetpoints());
        }
        return exit_code;
      });
}
