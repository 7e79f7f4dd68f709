// Driver plugin "teleop_master_sim": the seed's autonomous mode (chapter 6): the scenario's
// trajectory through the constrained WAM IK (SimMasterDriver). Params: robot_file,
// constraints_file, scenario, log_dir (optional: master_desired.csv is written there at the end).
#include <filesystem>

#include "../sim_master_driver.hpp"
#include "scripted_master_plugin.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"

namespace {

namespace plugin = teleop::master::plugin;

std::unique_ptr<teleop::master::MasterDriver> makeSim(const plugin::Params& params) {
  for (const auto& [key, value] : params) {
    if (key != "robot_file" && key != "constraints_file" && key != "scenario" && key != "log_dir")
      throw std::runtime_error("unknown param " + key + " (robot_file, constraints_file, scenario, log_dir)");
  }
  const auto robot = teleop::config::loadRobotConfig(plugin::required(params, "robot_file"));
  const auto scenario = teleop::config::loadScenario(plugin::required(params, "scenario"));
  const auto ik_params = teleop::config::applyScenario(
      scenario, teleop::config::loadMasterIkParams(plugin::required(params, "constraints_file")));
  std::fprintf(stderr, "master sim driver: scenario '%s' (%.1f s), constraint %s\n", scenario.name.c_str(),
               scenario.totalDuration(), teleop::ik::toString(scenario.constraint));
  return std::make_unique<teleop::master::SimMasterDriver>(robot.model, teleop::config::masterStartOf(scenario, robot),
                                                           ik_params, scenario);
}

void finishSim(const teleop::master::MasterDriver& driver, const plugin::Params& params) {
  const auto log_dir = params.find("log_dir");
  if (log_dir == params.end()) return;
  std::filesystem::create_directories(log_dir->second);
  static_cast<const teleop::master::SimMasterDriver&>(driver).writeLog(
      (std::filesystem::path(log_dir->second) / "master_desired.csv").string());
}

}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  if (host_abi_version != TELEOP_DRIVER_ABI_VERSION) return nullptr;
  return plugin::scriptedMasterApi<&makeSim, &finishSim>("sim");
}
