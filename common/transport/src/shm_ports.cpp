#include "teleop/transport/shm_ports.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <thread>
#include <utility>

namespace teleop::transport::shm {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSegmentPrefix = "fastrtps_port";

int domainFirstPort(std::uint32_t domain_id) { return kPortBase + kDomainGain * static_cast<int>(domain_id); }
bool inDomain(std::uint32_t domain_id, int port) {
  return port >= domainFirstPort(domain_id) && port < domainFirstPort(domain_id) + kDomainGain;
}

/// (device, inode) of every file some process holds a lock on (/proc/locks: "... MAJ:MIN:INODE ...",
/// major and minor in hex).
std::set<std::pair<std::uint64_t, std::uint64_t>> lockedFiles(const std::string& proc_dir) {
  std::set<std::pair<std::uint64_t, std::uint64_t>> locked;
  std::ifstream locks(proc_dir + "/locks");
  static const std::regex id(R"(^([0-9a-fA-F]+):([0-9a-fA-F]+):(\d+)$)");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream words(line);
    for (std::string word; words >> word;) {
      std::smatch match;
      if (!std::regex_match(word, match, id)) continue;
      const auto major = static_cast<unsigned>(std::stoul(match[1].str(), nullptr, 16));
      const auto minor = static_cast<unsigned>(std::stoul(match[2].str(), nullptr, 16));
      locked.insert({static_cast<std::uint64_t>(makedev(major, minor)), std::stoull(match[3].str())});
      break;
    }
  }
  return locked;
}

}  // namespace

int metatrafficUnicastPort(std::uint32_t domain_id, int participant_id) {
  return domainFirstPort(domain_id) + kMetatrafficUnicastOffset + kParticipantGain * participant_id;
}

int userUnicastPort(std::uint32_t domain_id, int participant_id) {
  return domainFirstPort(domain_id) + kUserUnicastOffset + kParticipantGain * participant_id;
}

int portOfFile(const std::string& name) {
  static const std::regex pattern(R"(^(?:sem\.)?fastrtps_port(\d{1,5})(?:_el|_mutex)?$)");
  std::smatch match;
  if (!std::regex_match(name, match, pattern)) return -1;
  // A named mutex is sem.<segment>_mutex; a bare <segment>_mutex or sem.<segment> is not Fast DDS's.
  const bool sem = name.rfind("sem.", 0) == 0;
  const bool mutex = name.size() > 6 && name.compare(name.size() - 6, 6, "_mutex") == 0;
  if (sem != mutex) return -1;
  return std::stoi(match[1].str());
}

std::map<int, PortState> scanDomainPorts(std::uint32_t domain_id, const std::string& shm_dir,
                                         const std::string& proc_dir) {
  std::map<int, PortState> ports;
  const auto locked = lockedFiles(proc_dir);
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(shm_dir, error)) {
    const std::string name = entry.path().filename().string();
    const int port = portOfFile(name);
    if (port < 0 || !inDomain(domain_id, port)) continue;
    PortState& state = ports[port];
    if (name.rfind("sem.", 0) == 0) {
      state.mutex = true;
    } else if (name.size() > 3 && name.compare(name.size() - 3, 3, "_el") == 0) {
      state.lock_file = true;
      struct stat info {};
      if (::stat(entry.path().c_str(), &info) == 0 &&
          locked.count({static_cast<std::uint64_t>(info.st_dev), static_cast<std::uint64_t>(info.st_ino)})) {
        state.owner_alive = true;
      }
    } else {
      state.segment = true;
    }
  }
  // Which processes map the port files: "/dev/shm/<name>" or "/dev/shm/<name> (deleted)".
  const std::string shm_prefix = fs::path(shm_dir).lexically_normal().string() + "/";
  for (const auto& process : fs::directory_iterator(proc_dir, error)) {
    const std::string pid = process.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(process.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const size_t at = line.find(shm_prefix + kSegmentPrefix);
      const size_t sem_at = line.find(shm_prefix + "sem." + kSegmentPrefix);
      const size_t start = at != std::string::npos ? at : sem_at;
      if (start == std::string::npos) continue;
      std::string name = line.substr(start + shm_prefix.size());
      const size_t deleted_at = name.find(" (deleted)");
      const bool deleted = deleted_at != std::string::npos;
      if (deleted) name.resize(deleted_at);
      const int port = portOfFile(name);
      if (port < 0 || !inDomain(domain_id, port)) continue;
      PortState& state = ports[port];
      state.mapped = true;
      if (deleted && name.rfind("sem.", 0) != 0) state.mapped_deleted = true;
    }
  }
  return ports;
}

int removeAbandonedPorts(std::map<int, PortState>& ports, const std::string& shm_dir) {
  int removed = 0;
  for (auto it = ports.begin(); it != ports.end();) {
    const PortState& state = it->second;
    if (!state.abandoned() || state.mapped) {
      ++it;
      continue;
    }
    const std::string segment = kSegmentPrefix + std::to_string(it->first);
    bool all_gone = true;
    for (const std::string& name : {segment, segment + "_el", "sem." + segment + "_mutex"}) {
      std::error_code error;
      if (fs::remove(fs::path(shm_dir) / name, error)) ++removed;
      all_gone = all_gone && !fs::exists(fs::path(shm_dir) / name, error);
    }
    it = all_gone ? ports.erase(it) : std::next(it);
  }
  return removed;
}

std::optional<int> restartSafeParticipantId(std::uint32_t domain_id, const std::map<int, PortState>& ports,
                                            const std::set<int>& taken) {
  auto fresh = [&](int port) {
    const auto found = ports.find(port);
    return found == ports.end() || found->second.freshForListener();
  };
  for (int id = 0; id <= kMaxParticipantId; ++id) {
    if (taken.count(id)) continue;
    if (fresh(metatrafficUnicastPort(domain_id, id)) && fresh(userUnicastPort(domain_id, id))) return id;
  }
  return std::nullopt;
}

ParticipantIdLock::ParticipantIdLock(std::uint32_t domain_id, const std::string& shm_dir, int timeout_ms) {
  const std::string path = shm_dir + "/teleop_participant_ids_d" + std::to_string(domain_id) + ".lock";
  fd_ = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if ((errno != EWOULDBLOCK && errno != EINTR) || std::chrono::steady_clock::now() >= deadline) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

ParticipantIdLock::~ParticipantIdLock() {
  if (fd_ >= 0) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace teleop::transport::shm
