#include "shm_cleanup.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace teleop::launch {
namespace {

namespace fs = std::filesystem;

// RTPS default port mapping: PB + DG * domain, PB = 7400, DG = 250.
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;

// The naming of Fast DDS 2.9's shared-memory files, in one place (C++ side): port segments
// fastrtps_port<N> with their lock file <name>_el and named mutex sem.<name>_mutex; data-sharing
// files fast_datasharing_<GUID prefix>_<entity>, whose GUID prefix octets 4 and 5 are the low 16
// bits of the writer's pid (little endian); other segments fastrtps_<random>.
const std::regex& portFile() {
  static const std::regex pattern(R"(^(?:sem\.)?fastrtps_port(\d+)(?:_el|_mutex)?$)");
  return pattern;
}
const std::regex& dataSharingFile() {
  static const std::regex pattern(
      R"(^(?:sem\.)?fast_datasharing_([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\..*$)");
  return pattern;
}
bool isFastDdsFile(const std::string& name) {
  for (const char* prefix : {"fastrtps_", "sem.fastrtps_", "fast_datasharing_", "sem.fast_datasharing_"}) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}
/// The low 16 bits of the writer's pid a data-sharing file is named after, or -1.
int dataSharingOwner(const std::string& name) {
  std::smatch match;
  if (!std::regex_match(name, match, dataSharingFile())) return -1;
  return std::stoi(match[5].str(), nullptr, 16) | (std::stoi(match[6].str(), nullptr, 16) << 8);
}

void addMappedShmFiles(const fs::path& maps_file, std::set<std::string>& mapped) {
  std::ifstream maps(maps_file);
  std::string line;
  while (std::getline(maps, line)) {
    const size_t at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string name = line.substr(at + std::string("/dev/shm/").size());
    const size_t deleted = name.find(" (deleted)");
    if (deleted != std::string::npos) name.resize(deleted);
    mapped.insert(name);
  }
}

std::set<std::string> mappedShmFiles() {
  std::set<std::string> mapped;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) addMappedShmFiles(entry.path() / "maps", mapped);
  return mapped;
}

}  // namespace

int removeUnusedPortFiles(std::uint32_t domain_id) {
  const std::regex& port_file = portFile();
  const int first = kPortBase + kDomainGain * static_cast<int>(domain_id);
  const std::set<std::string> mapped = mappedShmFiles();
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, port_file)) continue;
    const int port = std::stoi(match[1].str());
    if (port < first || port >= first + kDomainGain) continue;
    const std::string segment = "fastrtps_port" + match[1].str();
    if (mapped.count(segment) || mapped.count(segment + "_el") || mapped.count(name)) continue;
    if (fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

int removeUnusedDataSharingFiles(const std::vector<int>& pids) {
  std::set<int> pid16;
  for (int pid : pids) pid16.insert(pid & 0xFFFF);
  const std::set<std::string> mapped = mappedShmFiles();
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    if (mapped.count(name)) continue;
    const int owner = dataSharingOwner(name);
    if (owner >= 0 && pid16.count(owner) && fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

std::set<std::string> shmFilesOfProcess(int pid) {
  std::set<std::string> mapped;
  const fs::path proc = fs::path("/proc") / std::to_string(pid);
  std::error_code error;
  if (!fs::exists(proc, error)) return {};
  addMappedShmFiles(proc / "maps", mapped);
  std::set<std::string> files;
  for (const std::string& name : mapped) {
    if (!isFastDdsFile(name)) continue;
    files.insert(name);
    std::smatch match;
    if (std::regex_match(name, match, portFile())) {
      const std::string segment = "fastrtps_port" + match[1].str();
      files.insert({segment, segment + "_el", "sem." + segment + "_mutex"});
    }
  }
  for (const auto& entry : fs::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    if (dataSharingOwner(name) == (pid & 0xFFFF)) files.insert(name);
  }
  return existingShmFiles(files);
}

std::set<std::string> shmFilesOfRun(std::uint32_t domain_id, const std::vector<int>& pids) {
  const int first = kPortBase + kDomainGain * static_cast<int>(domain_id);
  std::set<int> pid16;
  for (int pid : pids) pid16.insert(pid & 0xFFFF);
  std::set<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (std::regex_match(name, match, portFile())) {
      const int port = std::stoi(match[1].str());
      if (port >= first && port < first + kDomainGain) files.insert(name);
    } else if (const int owner = dataSharingOwner(name); owner >= 0 && pid16.count(owner)) {
      files.insert(name);
    }
  }
  return files;
}

std::set<std::string> existingShmFiles(const std::set<std::string>& names) {
  std::set<std::string> existing;
  std::error_code error;
  for (const std::string& name : names) {
    if (fs::exists(fs::path("/dev/shm") / name, error)) existing.insert(name);
  }
  return existing;
}

}  // namespace teleop::launch
