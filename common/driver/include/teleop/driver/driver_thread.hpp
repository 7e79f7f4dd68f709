#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "teleop/driver/driver_plugin.hpp"
#include "teleop/driver/triple_buffer.hpp"

namespace teleop::driver {

/// A driver's own loop (docs/drivers.md, "The driver's own thread"): its thread, its rate and
/// its real-time settings, decoupled from the station's loop and DDS.
struct DriverThreadSettings {
  double rate_hz = 1000.0;
  int priority = 0;       ///< SCHED_FIFO priority of the driver's thread (1..98); 0: the process's scheduling
  std::vector<int> cpus;  ///< CPUs the driver's thread may run on; empty: the process's
  /// A set-point the station wrote longer ago than this is not written again: a station loop that
  /// stops (hangs) leaves the arm to its own command timeout instead of a set-point held forever.
  std::chrono::nanoseconds setpoint_max_age{std::chrono::milliseconds(50)};
};

/// How late the driver's thread woke for its cycles (against its absolute schedule).
struct CycleTiming {
  /// Lateness histogram: bin b counts wake-ups late by [2^(b-1), 2^b) us (bin 0: under 1 us).
  static constexpr std::size_t kBins = 24;
  std::array<std::uint64_t, kBins> histogram{};
  std::uint64_t cycles = 0;
  std::uint64_t missed = 0;  ///< whole periods skipped because a wake-up came a period or more late
  std::int64_t lateness_max_ns = 0;
  /// The lateness that `fraction` (0..1) of the cycles stayed under: the upper edge of its bin [ns].
  std::int64_t percentileNs(double fraction) const;
};

/// Runs a started DriverInstance (active, first read done) on a thread of its own: every period
/// it reads the arm (the newest measurement goes to the station) and writes the newest set-point
/// the station gave, checked and timed as DriverInstance does. The station's side (read, write)
/// neither waits nor allocates. The first failure latches a fault in the thread: it then neither
/// reads nor writes until recover(); a set-point from before the fault is never written after it.
/// A thread that gives no new measurement for the instance's max_measurement_age + max_call_time
/// + one period (a plugin call that never returns) is a fault the station sees at once (kStale),
/// and the thread latches it as soon as it runs again.
class DriverThread {
 public:
  /// Starts the thread; the real-time settings it may not use are warnings(). `instance` must
  /// outlive this object and is not called by anyone else while it runs.
  DriverThread(DriverInstance& instance, const teleop_driver_state& first_state,
               const DriverThreadSettings& settings);
  ~DriverThread();
  DriverThread(const DriverThread&) = delete;
  DriverThread& operator=(const DriverThread&) = delete;

  /// Station side: the newest measurement into `state`; the thread's latched fault if it has one
  /// (`state` then keeps the last good measurement).
  DriverStatus read(teleop_driver_state& state);
  /// Station side: the set-point the thread writes from its next cycle on; the latched fault if any.
  DriverStatus write(const double* position, std::uint32_t joint_count);
  /// At the operator's RESET, after a fault: the thread activates the plugin again and reads the
  /// arm; true once it did (waits up to `timeout`). No earlier set-point is written afterwards.
  bool recover(std::chrono::nanoseconds timeout);
  /// The fault's text (valid while read or write report one).
  std::string errorText() const;

  const std::vector<std::string>& warnings() const { return warnings_; }
  CycleTiming timing() const;
  std::uint64_t expiredSetpoints() const { return expired_.load(std::memory_order_relaxed); }

 private:
  struct Setpoint {
    std::array<double, TELEOP_DRIVER_MAX_JOINTS> position{};
    std::uint32_t joint_count = 0;
    std::int64_t written_mono_ns = 0;
    std::uint64_t generation = 0;  ///< the recover() count when written: older ones are never sent
  };

  void run();
  void cycle(std::int64_t now_mono_ns);
  void latch(DriverStatus status);
  void record(std::int64_t lateness_ns);
  /// Station side: true (and the thread told to latch) when the measurements stopped coming.
  bool stalled();

  DriverInstance& instance_;
  DriverThreadSettings settings_;
  std::int64_t period_ns_;
  TripleBuffer<teleop_driver_state> states_;
  TripleBuffer<Setpoint> setpoints_;
  teleop_driver_state state_{};          ///< the thread's
  teleop_driver_state station_state_{};  ///< the station's last good one
  Setpoint setpoint_{};                  ///< the thread's newest
  Setpoint station_setpoint_{};          ///< the station's scratch
  std::atomic<int> status_{static_cast<int>(DriverStatus::kOk)};
  char error_text_[TELEOP_DRIVER_ERROR_SIZE + 64] = {};
  std::atomic<std::uint64_t> generation_{0};  ///< recover() requests
  std::atomic<std::uint64_t> recovered_{0};   ///< requests answered
  std::atomic<bool> recover_ok_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> stall_seen_{false};  ///< the station found the thread hung: latch at the next cycle
  std::int64_t stall_after_ns_;
  std::int64_t last_write_mono_ns_ = 0;  ///< the thread's: its previous write (dt of the next)
  bool stalled_ = false;                 ///< the station's
  std::array<std::atomic<std::uint64_t>, CycleTiming::kBins> histogram_{};
  std::atomic<std::uint64_t> cycles_{0}, missed_{0}, expired_{0};
  std::atomic<std::int64_t> lateness_max_ns_{0};
  bool setpoint_live_ = false;      ///< the thread's: a set-point is being written
  bool recover_timed_out_ = false;  ///< the station's: the last recover() got no answer in time
  std::vector<std::string> warnings_;
  std::thread thread_;
};

}  // namespace teleop::driver
