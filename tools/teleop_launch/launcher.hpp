#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "teleop/process/transport_overrides.hpp"

namespace teleop::launch {

/// What teleop-launch was asked to run (its command line).
struct LaunchOptions {
  std::string scenario_file = std::string(TELEOP_SOURCE_DIR) + "/config/scenarios/demo.yaml";
  std::string deployment_file = std::string(TELEOP_SOURCE_DIR) + "/config/deployments/local.yaml";
  std::string out_dir;
  std::string bin_dir;
  /// Where the stations keep their e-stop latch; empty: OUT/state, emptied at every start.
  std::string state_dir;
  std::vector<std::string> event_texts;
  std::vector<std::string> wrap_texts;  ///< STATION=COMMAND PREFIX, e.g. "slave=ip netns exec teleop_slave"
  std::vector<std::string> env_texts;   ///< STATION=NAME=VALUE, e.g. "slave=FAKETIME=-1h"
  double startup_timeout_s = 20.0;
  // A secured start in which one pair of participants never finishes the PKI-DH handshake
  // (Fast DDS 2.9.1, docs/security.md "Known problems") is stopped and started again.
  int start_attempts = 3;
  bool engage = true;
  teleop::process::TransportOverrides overrides;
};

class LaunchRun;

/// One teleop-launch run: loads the deployment and scenario (throws CLI::ValidationError for a
/// bad option value, std::exception with context for a bad file), starts the three stations,
/// records, plays the scripted events and writes the run's folder.
class Launcher {
 public:
  explicit Launcher(const LaunchOptions& options);
  ~Launcher();
  /// The run's exit code (0: the scenario ran to its end).
  int run();
  std::uint32_t domainId() const;
  /// Every station process started during the run, restarts included.
  const std::vector<int>& stationPids() const;
  /// Notes in the run's files the shared-memory files left after the clean-up.
  void recordShmLeft();

 private:
  std::unique_ptr<LaunchRun> run_;
};

}  // namespace teleop::launch
