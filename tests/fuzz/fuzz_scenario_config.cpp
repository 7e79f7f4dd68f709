// libFuzzer harness: a scenario file (config/scenarios/*.yaml) through readScenario, then its
// slave IK overrides and its application to the master IK, as teleop-master and teleop-slave do.
#include "config_fuzz_support.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::fuzz::runConfigLoader(data, size, "scenario.yaml", [](const teleop::config::ConfigNode& root) {
    const teleop::config::ScenarioConfig scenario = teleop::config::readScenario(root);
    if (scenario.slave_ik) (void)teleop::config::applySlaveIkOverrides(*scenario.slave_ik, teleop::config::SlaveStationConfig().ik);
    (void)teleop::config::applyScenario(scenario, teleop::ik::MasterIkParams{});
    teleop::fuzz::requireFinite(scenario.totalDuration(), "scenario duration");
    teleop::fuzz::requireFinite(scenario.displacementAt(scenario.totalDuration()).sum(), "scenario displacement");
  });
  return 0;
}
