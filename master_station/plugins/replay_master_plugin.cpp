// Driver plugin "teleop_master_replay": a recorded master joint trajectory (ReplayMasterDriver).
// Params: robot_file, replay_file.
#include "../replay_master_driver.hpp"
#include "scripted_master_plugin.hpp"
#include "teleop/config/robot_config.hpp"

namespace {

namespace plugin = teleop::master::plugin;

std::unique_ptr<teleop::master::MasterDriver> makeReplay(const plugin::Params& params) {
  for (const auto& [key, value] : params) {
    if (key != "robot_file" && key != "replay_file")
      throw std::runtime_error("unknown param " + key + " (robot_file, replay_file)");
  }
  const auto robot = teleop::config::loadRobotConfig(plugin::required(params, "robot_file"));
  auto replay = std::make_unique<teleop::master::ReplayMasterDriver>(plugin::required(params, "replay_file"), robot.model);
  std::fprintf(stderr, "master replay driver: %zu samples from %s\n", replay->rowCount(),
               plugin::required(params, "replay_file").c_str());
  return replay;
}

void finishReplay(const teleop::master::MasterDriver&, const plugin::Params&) {}

}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  if (host_abi_version != TELEOP_DRIVER_ABI_VERSION) return nullptr;
  return plugin::scriptedMasterApi<&makeReplay, &finishReplay>("replay");
}
