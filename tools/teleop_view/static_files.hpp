#pragma once
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace teleop::view {

/// The page's files (the bundle the build made in web_dir), served by name. The names are the
/// folder's own listing, made once at start-up: regular files (no symbolic link, FIFO, device or
/// folder) whose names are made of [A-Za-z0-9._-] and do not start with '.'. A requested name is
/// looked up in that list before any file-system call, so "../x", "%2e%2e/x" or a FIFO are never
/// opened. A listed file is opened relative to the folder (openat) with O_NOFOLLOW | O_NONBLOCK
/// and read only when fstat says it is (still) a regular file of at most kMaxFileBytes.
class StaticFiles {
 public:
  static constexpr std::size_t kMaxFileBytes = 64u << 20;

  /// Opens and lists `dir`. Throws std::runtime_error when it cannot be opened or has no index.html.
  explicit StaticFiles(const std::string& dir);
  ~StaticFiles();
  StaticFiles(const StaticFiles&) = delete;
  StaticFiles& operator=(const StaticFiles&) = delete;

  bool listed(std::string_view name) const { return names_.count(std::string(name)) != 0; }
  /// The file's content; nullopt when not listed, or when it cannot be read now (`why` says
  /// what). Blocks only as long as reading a regular file does.
  std::optional<std::string> read(std::string_view name, std::string& why) const;
  static const char* contentType(std::string_view name);

 private:
  std::string dir_;
  int dir_fd_ = -1;
  std::set<std::string, std::less<>> names_;
};

}  // namespace teleop::view
