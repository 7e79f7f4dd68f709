// libFuzzer harness: a deployment file through readDeployment and the transport section reader,
// as every station does at start-up. The input is named as a file in config/deployments/ so that
// the relative robot, constraints and profiles paths of the seeds name real files and the
// fuzzer gets past them.
#include <filesystem>

#include "config_fuzz_support.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/process/transport_config_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = std::string(TELEOP_SOURCE_DIR) + "/config/deployments/fuzz_input.yaml";
  teleop::fuzz::runConfigLoader(data, size, file, [](const teleop::config::ConfigNode& root) {
    const teleop::config::DeploymentConfig deployment = teleop::config::readDeployment(root);
    teleop::fuzz::requireFinite(deployment.master.rate_hz + deployment.slave.rate_hz +
                                    teleop::config::toSeconds(deployment.slave.command_timeout),
                                "deployment rate");
    (void)teleop::process::readTransportConfig(deployment);
  });
  return 0;
}
