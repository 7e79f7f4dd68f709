// libFuzzer harness: a master IK / constraints file (config/master/wam_constraints.yaml) through
// readMasterIkParams, the code behind loadMasterIkParams.
#include "config_fuzz_support.hpp"
#include "teleop/config/master_ik_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::fuzz::runConfigLoader(data, size, "constraints.yaml", [](const teleop::config::ConfigNode& root) {
    const teleop::ik::MasterIkParams params = teleop::config::readMasterIkParams(root);
    teleop::fuzz::requireFinite(params.alpha + params.damping + params.position_gain + params.orientation_gain,
                                "master IK gain");
  });
  return 0;
}
