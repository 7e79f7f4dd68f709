#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace teleop::station {

/// What a latched e-stop remembers across a restart: when it counts as written and who wrote it,
/// so that a RESET written before it (old console history) can never clear it.
struct EstopRecord {
  std::int64_t latched_at_ns = 0;  ///< wall clock [ns]: a RESET must be written after this
  /// The one console writer (DDS writer GUID) whose ESTOPs make up the latch, if known: a RESET
  /// of that writer with a later sequence number was written after them, whatever the clocks say.
  std::optional<std::array<std::uint8_t, 16>> writer;
  std::uint64_t sequence = 0;  ///< the writer's sequence_number of its latest ESTOP
};

/// A station's e-stop state file, `<state_dir>/<station>.estop`. It fails closed: anything at the
/// path (a file, a dangling symbolic link, a directory, a FIFO) or any error examining it means
/// "e-stopped"; nothing is followed or opened that could block (lstat, O_NOFOLLOW, O_NONBLOCK).
/// The state directory is created 0700 and must belong to this user.
class EstopStateFile {
 public:
  /// Creates `state_dir` (0700) if needed. Throws std::runtime_error naming the path when it
  /// cannot be created, is not a directory, belongs to another user or cannot be written
  /// (set-up only).
  EstopStateFile(const std::string& state_dir, const std::string& station_name);

  /// Start-up: nullopt when nothing is at the path; otherwise the record, with the fields that
  /// could not be read taken from `fallback_latched_at_ns` (and an unknown writer), and
  /// `problem` saying why (empty when the file was a valid record).
  std::optional<EstopRecord> read(std::int64_t fallback_latched_at_ns, std::string& problem) const;
  /// Writes the record atomically (new 0600 file, fsync, rename, fsync of the directory).
  /// False if it could not; the station then still holds and reports it.
  bool write(const EstopRecord& record) const;
  /// Removes whatever is at the path. False if something is still there.
  bool remove() const;

  const std::string& path() const { return path_; }

 private:
  std::string dir_;
  std::string path_;
};

/// Where stations keep their state by default: $TELEOP_STATE_DIR, else
/// $XDG_STATE_HOME/teleop, else $HOME/.local/state/teleop.
std::string defaultStateDir();

}  // namespace teleop::station
