#include "teleop/station/estop_state_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace teleop::station {
namespace {

std::string errnoText(int error) { return std::strerror(error); }

const char* fileKind(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

bool parseHexGuid(const char* text, std::array<std::uint8_t, 16>& guid) {
  for (std::size_t i = 0; i < guid.size(); ++i) {
    unsigned int byte = 0;
    if (std::sscanf(text + 2 * i, "%2x", &byte) != 1) return false;
    guid[i] = static_cast<std::uint8_t>(byte);
  }
  return true;
}

// Parses the record's lines; false (the caller keeps the fallbacks) when latched_at_ns is missing.
bool parseRecord(const std::string& text, EstopRecord& record) {
  bool have_time = false;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    long long number = 0;
    unsigned long long unsigned_number = 0;
    char hex[33] = {};
    if (std::sscanf(line.c_str(), "latched_at_ns: %lld", &number) == 1) {
      record.latched_at_ns = number;
      have_time = true;
    } else if (std::sscanf(line.c_str(), "sequence: %llu", &unsigned_number) == 1) {
      record.sequence = unsigned_number;
    } else if (std::sscanf(line.c_str(), "writer: %32[0-9a-f]", hex) == 1 && std::strlen(hex) == 32) {
      std::array<std::uint8_t, 16> guid{};
      if (parseHexGuid(hex, guid)) record.writer = guid;
    }
  }
  return have_time;
}

}  // namespace

std::string defaultStateDir() {
  if (const char* dir = std::getenv("TELEOP_STATE_DIR"); dir != nullptr && *dir != '\0') return dir;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg != nullptr && *xdg != '\0')
    return std::string(xdg) + "/teleop";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::string(home) + "/.local/state/teleop";
  return "/var/lib/teleop";
}

EstopStateFile::EstopStateFile(const std::string& state_dir, const std::string& station_name)
    : dir_(state_dir), path_((std::filesystem::path(state_dir) / (station_name + ".estop")).string()) {
  const auto fail = [&](const std::string& why) {
    throw std::runtime_error("state directory '" + state_dir + "': " + why);
  };
  std::error_code error;
  std::filesystem::create_directories(state_dir, error);
  if (error) fail("cannot create it: " + error.message());
  struct stat info {};
  if (::stat(state_dir.c_str(), &info) != 0) fail("cannot examine it: " + errnoText(errno));
  if (!S_ISDIR(info.st_mode)) fail("is not a directory");
  // Another user could plant or remove the e-stop file: the directory must be this user's own.
  if (info.st_uid != ::geteuid()) {
    fail("belongs to uid " + std::to_string(info.st_uid) + ", not to this user (uid " +
         std::to_string(::geteuid()) + ")");
  }
  if ((info.st_mode & 077) != 0 && ::chmod(state_dir.c_str(), 0700) != 0)
    fail("cannot make it 0700: " + errnoText(errno));
  if (::access(state_dir.c_str(), W_OK | X_OK) != 0) fail("not writable: " + errnoText(errno));
}

std::optional<EstopRecord> EstopStateFile::read(std::int64_t fallback_latched_at_ns,
                                                std::string& problem) const {
  problem.clear();
  EstopRecord record;
  record.latched_at_ns = fallback_latched_at_ns;
  struct stat info {};
  if (::lstat(path_.c_str(), &info) != 0) {
    if (errno == ENOENT) return std::nullopt;
    problem = "cannot be examined (" + errnoText(errno) + ")";
    return record;
  }
  if (!S_ISREG(info.st_mode)) {
    problem = std::string("is ") + fileKind(info.st_mode);
    return record;
  }
  const int fd = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    problem = "cannot be opened (" + errnoText(errno) + ")";
    return record;
  }
  char buffer[1024];
  const ssize_t count = ::read(fd, buffer, sizeof buffer);
  ::close(fd);
  if (count < 0) {
    problem = "cannot be read (" + errnoText(errno) + ")";
    return record;
  }
  EstopRecord parsed;
  if (!parseRecord(std::string(buffer, static_cast<std::size_t>(count)), parsed)) {
    problem = "holds no e-stop time";
    return record;
  }
  return parsed;
}

bool EstopStateFile::write(const EstopRecord& record) const {
  const std::string temporary = path_ + ".tmp";
  if (::unlink(temporary.c_str()) != 0 && errno != ENOENT) return false;
  // O_EXCL | O_NOFOLLOW: a link planted at the temporary name is never written through.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  char text[256];
  char writer[33] = "unknown";
  if (record.writer) {
    for (std::size_t i = 0; i < 16; ++i) std::snprintf(writer + 2 * i, 3, "%02x", (*record.writer)[i]);
  }
  const int length = std::snprintf(text, sizeof text,
                                   "estopped: cleared only by an operator RESET written after latched_at_ns\n"
                                   "latched_at_ns: %" PRId64 "\nwriter: %s\nsequence: %" PRIu64 "\n",
                                   record.latched_at_ns, writer, record.sequence);
  const bool written =
      length > 0 && ::write(fd, text, static_cast<std::size_t>(length)) == length && ::fsync(fd) == 0;
  ::close(fd);
  if (!written || std::rename(temporary.c_str(), path_.c_str()) != 0) {
    ::unlink(temporary.c_str());
    return false;
  }
  // The rename itself must reach the disk before the e-stop counts as kept.
  const int dir_fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) return false;
  const bool synced = ::fsync(dir_fd) == 0;
  ::close(dir_fd);
  return synced;
}

bool EstopStateFile::remove() const {
  if (::unlink(path_.c_str()) == 0 || errno == ENOENT) return true;
  if (errno == EISDIR && ::rmdir(path_.c_str()) == 0) return true;
  return false;
}

}  // namespace teleop::station
