#include "static_files.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace teleop::view {
namespace {

bool plainName(std::string_view name) {
  if (name.empty() || name.front() == '.') return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  }
  return true;
}

bool endsWith(std::string_view name, std::string_view suffix) {
  return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
}

}  // namespace

StaticFiles::StaticFiles(const std::string& dir) : dir_(dir) {
  dir_fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd_ < 0)
    throw std::runtime_error("cannot open the page's folder " + dir + ": " + std::strerror(errno));
  const int list_fd = ::dup(dir_fd_);
  DIR* listing = list_fd < 0 ? nullptr : ::fdopendir(list_fd);
  if (!listing) {
    if (list_fd >= 0) ::close(list_fd);
    ::close(dir_fd_);
    throw std::runtime_error("cannot list the page's folder " + dir + ": " + std::strerror(errno));
  }
  while (const dirent* entry = ::readdir(listing)) {
    struct stat info {};
    if (!plainName(entry->d_name)) continue;
    if (::fstatat(dir_fd_, entry->d_name, &info, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(info.st_mode))
      continue;
    names_.insert(entry->d_name);
  }
  ::closedir(listing);
  if (!listed("index.html")) {
    ::close(dir_fd_);
    throw std::runtime_error("no page in " + dir +
                             " (index.html): build the target teleop-view-web, or --web-dir");
  }
}

StaticFiles::~StaticFiles() {
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

std::optional<std::string> StaticFiles::read(std::string_view name, std::string& why) const {
  if (!listed(name)) {
    why = "not in the page's folder";
    return std::nullopt;
  }
  const std::string file(name);
  const int fd = ::openat(dir_fd_, file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  struct stat info {};
  std::optional<std::string> content;
  if (::fstat(fd, &info) != 0) {
    why = std::strerror(errno);
  } else if (!S_ISREG(info.st_mode)) {
    why = "no longer a regular file";
  } else if (static_cast<std::size_t>(info.st_size) > kMaxFileBytes) {
    why = "larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB";
  } else {
    std::string body(static_cast<std::size_t>(info.st_size), '\0');
    std::size_t got = 0;
    while (got < body.size()) {
      const ssize_t n = ::read(fd, body.data() + got, body.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // shorter than fstat said (being rewritten): serve what is there
      got += static_cast<std::size_t>(n);
    }
    body.resize(got);
    content = std::move(body);
  }
  ::close(fd);
  return content;
}

const char* StaticFiles::contentType(std::string_view name) {
  if (endsWith(name, ".html")) return "text/html; charset=utf-8";
  if (endsWith(name, ".js")) return "text/javascript; charset=utf-8";
  if (endsWith(name, ".css")) return "text/css; charset=utf-8";
  if (endsWith(name, ".json") || endsWith(name, ".map")) return "application/json";
  if (endsWith(name, ".png")) return "image/png";
  return "application/octet-stream";
}

}  // namespace teleop::view
