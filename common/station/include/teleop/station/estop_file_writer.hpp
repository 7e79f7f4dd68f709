#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "teleop/station/estop_state_file.hpp"

namespace teleop::station {

/// Keeps a station's e-stop state file equal to the state the loop posted last, on a thread of
/// its own: the file's two fsyncs (tens of milliseconds on a busy disk) never hold up a cycle, so
/// an e-stop's brake reaches the driver at once and no cycle's timing carries the disk's delay.
class EstopFileWriter {
 public:
  /// `file` must outlive the writer.
  explicit EstopFileWriter(const EstopStateFile& file);
  /// Finishes what was posted last (a station that stops right after an e-stop still keeps it).
  ~EstopFileWriter();
  EstopFileWriter(const EstopFileWriter&) = delete;
  EstopFileWriter& operator=(const EstopFileWriter&) = delete;

  /// Loop: the file is to hold `record` (nullopt: nothing at the path). A brief lock, no I/O, no
  /// allocation. Returns the post's number, for done().
  std::uint64_t post(const std::optional<EstopRecord>& record);
  /// Whether the post numbered `post` (or a later one) has been carried out (or has failed).
  bool done(std::uint64_t post) const { return applied_.load(std::memory_order_acquire) >= post; }
  /// Writes and removals that failed so far.
  std::uint64_t failures() const { return failures_.load(std::memory_order_acquire); }
  /// Blocks until the last post has been carried out (tests, shutdown).
  void flush();

 private:
  void run();

  const EstopStateFile& file_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::optional<EstopRecord> wanted_;
  std::uint64_t posted_ = 0;
  bool stopping_ = false;
  std::atomic<std::uint64_t> applied_{0};
  std::atomic<std::uint64_t> failures_{0};
  std::thread thread_;  // last: starts once the rest is set up
};

}  // namespace teleop::station
