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

std::set<std::string> mappedShmFiles() {
  std::set<std::string> mapped;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    std::ifstream maps(entry.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const size_t at = line.find("/dev/shm/");
      if (at != std::string::npos) mapped.insert(fs::path(line.substr(at)).filename().string());
    }
  }
  return mapped;
}

}  // namespace

int removeUnusedPortFiles(std::uint32_t domain_id) {
  static const std::regex port_file(R"(^(?:sem\.)?fastrtps_port(\d+)(?:_el|_mutex)?$)");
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
  static const std::regex guid_file(R"(^(?:sem\.)?fast_datasharing_([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\.([0-9a-f]{2})\..*$)");
  std::set<int> pid16;
  for (int pid : pids) pid16.insert(pid & 0xFFFF);
  const std::set<std::string> mapped = mappedShmFiles();
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, guid_file) || mapped.count(name)) continue;
    const int owner = std::stoi(match[5].str(), nullptr, 16) | (std::stoi(match[6].str(), nullptr, 16) << 8);
    if (pid16.count(owner) && fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

}  // namespace teleop::launch
