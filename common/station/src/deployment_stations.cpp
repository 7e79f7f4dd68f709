#include "teleop/station/deployment_stations.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace teleop::station {

std::vector<std::string> deploymentStations(const config::DeploymentConfig& deployment) {
  return {"master", "mapper", deployment.mapper.slave_name};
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

}  // namespace teleop::station
