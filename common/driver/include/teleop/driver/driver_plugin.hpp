#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "teleop/driver/driver_api.h"

namespace teleop::driver {

/// A plugin that cannot be loaded or set up: the message names the file and what is wrong.
class DriverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One loaded driver plugin (the shared object and its checked entry table); unloaded when the
/// last DriverInstance of it is gone.
class DriverPlugin {
 public:
  /// `name_or_path`: a path (with a '/'), or a plugin name looked up as lib<name>.so in each of
  /// `search_dirs` in turn. Throws DriverError for a file that is missing or not a loadable
  /// shared object, a missing teleop_driver_entry, an entry that returns no table, another ABI
  /// version, a table with a function missing, or no position command mode.
  static std::shared_ptr<const DriverPlugin> load(const std::string& name_or_path,
                                                  const std::vector<std::string>& search_dirs);
  ~DriverPlugin();
  DriverPlugin(const DriverPlugin&) = delete;
  DriverPlugin& operator=(const DriverPlugin&) = delete;

  const teleop_driver_api& api() const { return *api_; }
  const std::string& path() const { return path_; }
  /// "name (path)" for messages.
  std::string describe() const;

 private:
  DriverPlugin(void* handle, const teleop_driver_api* api, std::string path)
      : handle_(handle), api_(api), path_(std::move(path)) {}
  void* handle_;
  const teleop_driver_api* api_;
  std::string path_;
};

/// The arm a driver is created for (from the robot file) and the deployment's driver params.
struct DriverSetup {
  std::vector<std::string> joint_names;
  std::vector<double> initial_position, position_min, position_max, velocity_max;
  double cycle_s = 0.01;
  std::vector<std::pair<std::string, std::string>> params;
  /// A read whose measurement is older than this (or not newer than the previous one for that
  /// long) is stale; a read or write that takes longer is an overrun. Both fault the driver.
  std::chrono::nanoseconds max_measurement_age{std::chrono::milliseconds(50)};
  std::chrono::nanoseconds max_call_time{std::chrono::milliseconds(50)};
};

/// What a read or write came to: kOk, or why the driver is now in fault.
enum class DriverStatus {
  kOk,
  kFailed,        ///< the call returned TELEOP_DRIVER_ERROR (its text: errorText())
  kArmFault,      ///< read: the arm reports a fault code
  kWrongCount,    ///< read: another joint count than the arm's
  kNonFinite,     ///< read: a position, velocity or effort is NaN or infinite
  kStale,         ///< read: the measurement is older than max_measurement_age, or went back in time
  kOverrun,       ///< the call took longer than max_call_time
  kNotActive,     ///< called while not active (after a fault, before activate())
};
const char* toString(DriverStatus status);

/// One instance of a plugin through its lifecycle: create and configure at construction,
/// activate(), then read() / write() per cycle, deactivate and destroy at destruction. Every
/// read is checked (fault code, joint count, finite values, age) and every call is timed; the
/// first failure calls the plugin's on_error and leaves the instance inactive, so nothing more
/// is written until activate() succeeds again. read() and write() allocate nothing.
class DriverInstance {
 public:
  /// Throws DriverError with the plugin's own text when create or configure fails, or for an
  /// arm of more than TELEOP_DRIVER_MAX_JOINTS joints.
  DriverInstance(std::shared_ptr<const DriverPlugin> plugin, const DriverSetup& setup);
  ~DriverInstance();
  DriverInstance(const DriverInstance&) = delete;
  DriverInstance& operator=(const DriverInstance&) = delete;

  /// Activates (again, after a fault); false with errorText() when the plugin refuses.
  bool activate();
  /// Set-up: activate() and the first read() (at the wall clock now) into `state`; throws
  /// DriverError naming the plugin when either fails.
  void start(teleop_driver_state& state);
  bool active() const { return active_; }

  /// The newest measurement into `state` (checked as above; the previous good one is kept on a
  /// failure). `now_ns`: the station's wall clock of the cycle, passed to the plugin.
  DriverStatus read(std::int64_t now_ns, teleop_driver_state& state);
  /// One position set-point for the arm's joints.
  DriverStatus write(const double* position, std::uint32_t joint_count, double dt_s);
  /// One effort set-point (joint torques [N m]) for a plugin that declares the effort mode;
  /// kFailed (a fault) for one that does not, or for a non-finite torque.
  DriverStatus writeEffort(const double* effort, std::uint32_t joint_count, double dt_s);
  /// The plugin declares TELEOP_DRIVER_MODE_EFFORT.
  bool takesEffort() const;
  /// A station event (TELEOP_DRIVER_EVENT_*) at the station's wall clock `now_ns`; kOk when the
  /// plugin has no on_event. A failure is a fault like a failed read.
  DriverStatus notify(std::uint32_t event, std::int64_t now_ns);

  /// Why the last call failed: the plugin's text, or the check that failed.
  const std::string& errorText() const { return error_text_; }
  const DriverPlugin& plugin() const { return *plugin_; }
  const DriverSetup& setup() const { return setup_; }
  /// Calls that took longer than one cycle (counted, not a fault below max_call_time).
  std::uint64_t slowCalls() const { return slow_calls_; }
  /// The longest read or write so far.
  std::chrono::nanoseconds longestCall() const { return longest_call_; }

 private:
  DriverStatus fail(DriverStatus status, const char* what);
  /// Hands command_ (its mode and values set) to the plugin's write, timed.
  DriverStatus submit(double dt_s);
  /// The call's duration against the bounds; kOverrun (and a fault) beyond max_call_time.
  bool timed(std::chrono::steady_clock::time_point start);

  std::shared_ptr<const DriverPlugin> plugin_;
  DriverSetup setup_;
  std::vector<const char*> names_, keys_, values_;  ///< the C views create() gets
  teleop_driver* self_ = nullptr;
  bool active_ = false;
  std::uint32_t joint_count_;
  teleop_driver_state last_good_{};
  std::int64_t last_stamp_ns_ = 0;
  teleop_driver_command command_{};
  char error_[TELEOP_DRIVER_ERROR_SIZE] = {};
  std::string error_text_;
  std::uint64_t slow_calls_ = 0;
  std::chrono::nanoseconds longest_call_{0};
};

/// CLOCK_REALTIME [ns]: the stations' wall clock, as read() and on_event want it.
std::int64_t wallClockNs();
/// CLOCK_MONOTONIC [ns]: what measurements are stamped on (teleop_driver_state::stamp_ns).
std::int64_t monotonicNs();

/// The folders a plugin name is looked up in: $TELEOP_DRIVER_PATH (colon-separated), then the
/// driver folder next to the running program (<bin>/../lib/teleop/drivers), then the installed
/// one.
std::vector<std::string> driverSearchPath();

}  // namespace teleop::driver
