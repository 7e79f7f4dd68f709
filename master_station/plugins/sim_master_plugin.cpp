// Driver plugin "teleop_master_sim": the seed's autonomous mode (chapter 6): the scenario's
// trajectory through the constrained WAM IK (SimMasterDriver). Params: robot_file,
// constraints_file, scenario, log_dir (optional: master_desired.csv is written there at the end),
// device (optional, force feedback: "mass,damping,hand_stiffness,hand_damping" of the device and
// the modelled hand that holds it, MasterDeviceParams; with it the plugin takes effort set-points).
#include <cstdio>
#include <filesystem>

#include "../sim_master_driver.hpp"
#include "scripted_master_plugin.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"

namespace {

namespace plugin = teleop::master::plugin;

// "mass,damping,hand_stiffness,hand_damping"; MasterDevice checks the values.
teleop::bilateral::MasterDeviceParams deviceParams(const std::string& text) {
  double v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    throw std::runtime_error("param device '" + text +
                             "': expected mass,damping,hand_stiffness,hand_damping");
  return {v[0], v[1], v[2], v[3]};
}

std::unique_ptr<teleop::master::MasterDriver> makeSim(const plugin::Params& params) {
  for (const auto& [key, value] : params) {
    if (key != "robot_file" && key != "constraints_file" && key != "scenario" && key != "log_dir" &&
        key != "device")
      throw std::runtime_error("unknown param " + key +
                               " (robot_file, constraints_file, scenario, log_dir, device)");
  }
  const auto robot = teleop::config::loadRobotConfig(plugin::required(params, "robot_file"));
  const auto scenario = teleop::config::loadScenario(plugin::required(params, "scenario"));
  const auto ik_params = teleop::config::applyScenario(
      scenario, teleop::config::loadMasterIkParams(plugin::required(params, "constraints_file")));
  std::fprintf(stderr, "master sim driver: scenario '%s' (%.1f s), constraint %s\n", scenario.name.c_str(),
               scenario.totalDuration(), teleop::ik::toString(scenario.constraint));
  auto driver = std::make_unique<teleop::master::SimMasterDriver>(
      robot.model, teleop::config::masterStartOf(scenario, robot), ik_params, scenario);
  if (const auto device = params.find("device"); device != params.end()) {
    driver->holdByHand(deviceParams(device->second));
    std::fprintf(stderr, "master sim driver: the EE is a device held by a modelled hand (%s)\n",
                 device->second.c_str());
  }
  return driver;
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
  return plugin::scriptedMasterApi<&makeSim, &finishSim, true>("sim");
}
