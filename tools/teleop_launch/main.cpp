// teleop-launch: runs a scenario end to end with the three stations as separate processes on
// this machine, records what crosses DDS, and stops everything cleanly.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>

#include "launcher.hpp"
#include "shm_cleanup.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/shutdown_signal.hpp"
#include "teleop/process/transport_config_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-launch: run a scenario with master station, mapper and slave station as separate processes"};
  teleop::launch::LaunchOptions options;
  teleop::process::addFileOption(app, "--scenario", options.scenario_file, "scenario file");
  teleop::process::addFileOption(app, "--config", options.deployment_file, "deployment file");
  app.add_option("--out", options.out_dir, "folder for the recordings and logs")->required();
  app.add_option("--bin-dir", options.bin_dir, "folder of the station executables (default: this program's)");
  app.add_option(
      "--state-dir", options.state_dir,
      "folder where the stations keep their e-stop latch (default: OUT/state, emptied at the start; "
      "a folder given here is not emptied: a latch found there counts)");
  app.add_option(
      "--at", options.event_texts,
      "scripted event T=ACTION, T seconds after the engage: engage, disengage, estop, reset, "
      "scale:C[:CR], stop:STATION, kill:STATION, start:STATION, pause:STATION (SIGSTOP: a hung station), "
      "resume:STATION, run:SHELL_COMMAND (repeatable; run: "
      "starts the command as the launcher's child, log run_K.log, environment TELEOP_LAUNCH_DOMAIN_ID, "
      "TELEOP_LAUNCH_CONFIG, TELEOP_LAUNCH_OUT)");
  app.add_option(
      "--wrap", options.wrap_texts,
      "STATION=COMMAND: start that station through COMMAND, e.g. 'slave=/usr/sbin/ip netns exec ns_slave' "
      "(repeatable)");
  app.add_option("--station-env", options.env_texts,
                 "STATION=NAME=VALUE: start that station with the environment variable set, e.g. "
                 "'slave=LD_PRELOAD=/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1' (repeatable)");
  app.add_option("--startup-timeout", options.startup_timeout_s,
                 "seconds to wait for every station's first status")
      ->capture_default_str();
  app.add_option("--start-attempts", options.start_attempts,
                 "starts of the run when the stations are not ready within --startup-timeout (a stalled DDS "
                 "Security handshake): the later ones begin from scratch")
      ->capture_default_str()
      ->check(CLI::Range(1, 5));
  app.add_flag("!--no-engage", options.engage, "do not engage at the start (use --at T=engage)");
  teleop::process::addTransportOptions(app, options.overrides);
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  teleop::process::ShutdownSignal::install();
  try {
    teleop::launch::Launcher launcher(options);
    const int code = launcher.run();
    // Every participant of the run is gone: remove the shared-memory files Fast DDS left behind.
    if (std::system("command -v fastdds >/dev/null 2>&1 && fastdds shm clean >/dev/null 2>&1") != 0) {
      std::fprintf(stderr, "[launch] note: 'fastdds shm clean' unavailable\n");
    }
    teleop::launch::removeUnusedPortFiles(launcher.domainId());
    teleop::launch::removeUnusedDataSharingFiles(launcher.stationPids());
    launcher.recordShmLeft();
    return code;
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "teleop-launch: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-launch: %s\n", e.what());
    return 1;
  }
}
