#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace teleop::view {

/// What the viewer's server refused or could not do. Each is counted; the log (stderr) gets
/// the first of each kind at once and then at most one line per kind per period, so that a
/// flood of requests costs no flood of log lines.
enum class Incident {
  kForeignHost,      ///< a Host that is not this server's address (DNS rebinding, a proxy)
  kForeignOrigin,    ///< an Origin of another site (or none on a WebSocket upgrade)
  kNoToken,          ///< a request without the run's token (bound beyond 127.0.0.1)
  kNotServed,        ///< a file name not in the page folder's listing (e.g. "../")
  kConnectionCap,    ///< a connection over --max-connections, closed at once
  kRequestTooLarge,  ///< an HTTP request or a WebSocket message over its limit
  kBadControl,       ///< a WebSocket message that is no control message (ignored)
  kSlowClient,       ///< a request not read, or a frame not written, within --client-timeout-s
  kAcceptError,      ///< accept() failed (e.g. EMFILE), retried after a back-off
};
constexpr std::size_t kIncidentKinds = 9;

class IncidentLog {
 public:
  using Clock = std::chrono::steady_clock;
  explicit IncidentLog(Clock::duration period = std::chrono::seconds(10)) : period_(period) {}

  /// Counts one; logs it when it is the first of its kind, or the kind's period has passed
  /// (then with the count since the last line). `detail` is what the client sent (shown
  /// printable-only and cut to 80 characters). One thread only (the server's I/O thread).
  void note(Incident kind, std::string_view detail);
  /// Logs the kinds with counts not yet logged whose period has passed. Same thread as note().
  void flush();

  /// Any thread.
  std::uint64_t count(Incident kind) const { return counts_[index(kind)].load(std::memory_order_relaxed); }
  /// "3 foreign Host, 1 connection over the cap" (kinds with a count), or "none".
  std::string summary() const;

 private:
  static std::size_t index(Incident kind) { return static_cast<std::size_t>(kind); }
  void writeLine(Incident kind, std::string_view detail, std::uint64_t since_last, Clock::time_point now);

  const Clock::duration period_;
  std::array<std::atomic<std::uint64_t>, kIncidentKinds> counts_{};
  std::array<std::uint64_t, kIncidentKinds> logged_{};  ///< count when the last line was written
  std::array<Clock::time_point, kIncidentKinds> last_line_{};
  std::array<bool, kIncidentKinds> ever_logged_{};
};

}  // namespace teleop::view
