#include "teleop/station/estop_latch.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace teleop::station {
namespace {

std::string errnoText() { return std::strerror(errno); }

}  // namespace

std::string defaultStateDir() {
  if (const char* dir = std::getenv("TELEOP_STATE_DIR"); dir != nullptr && *dir != '\0') return dir;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg != nullptr && *xdg != '\0') return std::string(xdg) + "/teleop";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') return std::string(home) + "/.local/state/teleop";
  return "/var/lib/teleop";
}

EstopLatch::EstopLatch(const std::string& state_dir, const std::string& station_name)
    : path_((std::filesystem::path(state_dir) / (station_name + ".estop")).string()) {
  std::error_code error;
  std::filesystem::create_directories(state_dir, error);
  if (error) throw std::runtime_error("state directory '" + state_dir + "': cannot create it: " + error.message());
  if (::access(state_dir.c_str(), W_OK | X_OK) != 0) {
    throw std::runtime_error("state directory '" + state_dir + "': not writable: " + errnoText());
  }
  latched_at_start_ = std::filesystem::exists(path_, error);
  pending_start_trip_ = latched_at_start_;
  persisted_ = latched_at_start_;
}

void EstopLatch::onOperatorCommandArrival(void* latch, const msg::OperatorCommand& command,
                                          const transport::SampleOrigin& /*origin*/) {
  if (command.kind() == msg::OPERATOR_ESTOP) {
    static_cast<EstopLatch*>(latch)->arrived_.fetch_add(1, std::memory_order_release);
  }
}

bool EstopLatch::takeTrip() {
  const std::uint64_t arrived = arrived_.load(std::memory_order_acquire);
  const bool tripped = arrived != taken_ || pending_start_trip_;
  taken_ = arrived;
  pending_start_trip_ = false;
  return tripped;
}

bool EstopLatch::persistEstop() {
  if (persisted_) return true;
  const std::string temporary = path_ + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  static constexpr char kText[] = "estopped: cleared only by an operator RESET\n";
  const bool written = ::write(fd, kText, sizeof kText - 1) == static_cast<ssize_t>(sizeof kText - 1) &&
                       ::fsync(fd) == 0;
  ::close(fd);
  persisted_ = written && std::rename(temporary.c_str(), path_.c_str()) == 0;
  return persisted_;
}

bool EstopLatch::persistReset() {
  persisted_ = false;
  return std::remove(path_.c_str()) == 0 || errno == ENOENT;
}

}  // namespace teleop::station
