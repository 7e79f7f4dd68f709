#include "teleop/console/deployment_stations.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace teleop::console {

std::vector<std::string> deploymentStations(const config::DeploymentConfig& deployment) {
  return {"master", "mapper", deployment.mapper.slave_name};
}

std::vector<SilenceWatch::Stream> deploymentStreams(const config::DeploymentConfig& d, double silence_s) {
  const auto bound = [silence_s](double rate_hz) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(std::max(silence_s, 3.0 / rate_hz)));
  };
  const std::vector<std::string> names = deploymentStations(d);  // master, mapper, slave
  return {{names[0], "joint state", bound(d.master.rate_hz)},
          {names[0], "status", bound(d.master.status_rate_hz)},
          {names[1], "status", bound(d.mapper.status_rate_hz)},
          {names[2], "joint state", bound(d.slave.rate_hz)},
          {names[2], "status", bound(d.slave.status_rate_hz)}};
}

std::string defaultDeploymentFile() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TELEOP_DEPLOYMENT"); env != nullptr && *env != '\0') {
    if (!fs::is_regular_file(env)) {
      throw std::runtime_error(std::string("TELEOP_DEPLOYMENT names '") + env + "', which is not a file");
    }
    return env;
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  std::string tried;
  if (!error) {
    const fs::path bin = exe.parent_path();
    for (const fs::path& candidate : {bin / "../../config/deployments/local.yaml",
                                      bin / "../share/teleop/config/deployments/local.yaml"}) {
      const fs::path normal = candidate.lexically_normal();
      if (fs::is_regular_file(normal, error)) return normal.string();
      tried += (tried.empty() ? "" : ", ") + normal.string();
    }
  }
  throw std::runtime_error("no deployment file given: pass --config FILE or set TELEOP_DEPLOYMENT (tried " +
                           (tried.empty() ? std::string("nothing: /proc/self/exe unreadable") : tried) + ")");
}

}  // namespace teleop::console
