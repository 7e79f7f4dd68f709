// libFuzzer harness: a slave IK section (slave_station.ik of a deployment, slave_ik of a scenario)
// through readSlaveIkParams over the deployment defaults.
#include "config_fuzz_support.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/slave_ik_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::fuzz::runConfigLoader(data, size, "slave_ik.yaml", [](const teleop::config::ConfigNode& root) {
    const teleop::ik::SlaveIkParams params = teleop::config::readSlaveIkParams(root, teleop::config::SlaveStationConfig().ik);
    teleop::fuzz::requireFinite(params.damping + params.tolerance + params.max_step_rad, "slave IK parameter");
  });
  return 0;
}
