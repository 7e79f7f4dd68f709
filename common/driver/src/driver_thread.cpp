#include "teleop/driver/driver_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "teleop/driver/cpu_set.hpp"
#include "teleop/time/duration.hpp"

namespace teleop::driver {
namespace {

timespec toTimespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

// The period of a valid rate; throws for another one (before anything is computed from it).
std::int64_t periodNs(double rate_hz) {
  if (!(rate_hz >= 1 && rate_hz <= 20000))
    throw std::invalid_argument("driver thread rate " + std::to_string(rate_hz) + " Hz: expected [1, 20000]");
  return static_cast<std::int64_t>(1e9 / rate_hz);
}

std::size_t binOf(std::int64_t lateness_ns) {
  std::size_t bin = 0;
  for (std::int64_t us = lateness_ns / 1000; us > 0 && bin + 1 < CycleTiming::kBins; us >>= 1) ++bin;
  return bin;
}

}  // namespace

std::int64_t CycleTiming::percentileNs(double fraction) const {
  std::uint64_t total = 0;
  for (const std::uint64_t n : histogram) total += n;
  if (total == 0) return 0;
  const double wanted = fraction * static_cast<double>(total);
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    seen += histogram[b];
    if (static_cast<double>(seen) >= wanted) return (std::int64_t{1} << b) * 1000;
  }
  return lateness_max_ns;
}

DriverThread::DriverThread(DriverInstance& instance, const teleop_driver_state& first_state,
                           const DriverThreadSettings& settings)
    : instance_(instance),
      settings_(settings),
      period_ns_(periodNs(settings.rate_hz)),
      states_(first_state),
      state_(first_state),
      station_state_(first_state),
      stall_after_ns_(instance.setup().max_measurement_age.count() + instance.setup().max_call_time.count() +
                      period_ns_) {
  warnings_.reserve(2);  // no allocation can throw once the thread runs
  thread_ = std::thread([this] { run(); });
  // The thread's own real-time settings; what the process may not use is said, not fatal.
  if (!settings.cpus.empty()) {
    const cpu_set_t set = cpuSetOf(settings.cpus);
    if (const int e = pthread_setaffinity_np(thread_.native_handle(), sizeof set, &set); e != 0)
      warnings_.push_back("driver_thread.cpus [" + cpuListText(settings.cpus) + "] not applied (" +
                          std::strerror(e) + "): any CPU");
  }
  if (settings.priority > 0) {
    sched_param param{};
    param.sched_priority = settings.priority;
    if (const int e = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &param); e != 0) {
      warnings_.push_back("driver_thread.priority " + std::to_string(settings.priority) +
                          " not applied (SCHED_FIFO: " + std::strerror(e) +
                          "; needs CAP_SYS_NICE or RLIMIT_RTPRIO): normal scheduling");
    }
  }
}

DriverThread::~DriverThread() {
  stop_.store(true, std::memory_order_release);
  thread_.join();
}

void DriverThread::run() {
  std::int64_t next_ns = monotonicNs();
  while (!stop_.load(std::memory_order_acquire)) {
    next_ns += period_ns_;
    const timespec wake = toTimespec(next_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
    }
    const std::int64_t now_ns = monotonicNs();
    const std::int64_t lateness_ns = now_ns - next_ns;
    record(lateness_ns);
    if (lateness_ns >= period_ns_) {  // behind by whole periods: skip them, keep the schedule's phase
      const std::int64_t skipped = lateness_ns / period_ns_;
      missed_.fetch_add(static_cast<std::uint64_t>(skipped), std::memory_order_relaxed);
      next_ns += skipped * period_ns_;
    }
    cycle(now_ns);
  }
}

void DriverThread::record(std::int64_t lateness_ns) {
  if (lateness_ns < 0) lateness_ns = 0;
  histogram_[binOf(lateness_ns)].fetch_add(1, std::memory_order_relaxed);
  cycles_.fetch_add(1, std::memory_order_relaxed);
  if (lateness_ns > lateness_max_ns_.load(std::memory_order_relaxed))
    lateness_max_ns_.store(lateness_ns, std::memory_order_relaxed);
}

void DriverThread::latch(DriverStatus status) {
  std::snprintf(error_text_, sizeof error_text_, "%s", instance_.errorText().c_str());
  status_.store(static_cast<int>(status), std::memory_order_release);
}

void DriverThread::cycle(std::int64_t now_mono_ns) {
  const std::uint64_t answered = recovered_.load(std::memory_order_relaxed);
  const std::uint64_t asked = generation_.load(std::memory_order_acquire);
  if (stall_seen_.load(std::memory_order_acquire) && status_.load(std::memory_order_relaxed) == 0) {
    // The station saw this thread hung (a call that did not return): that is a fault here too.
    std::snprintf(error_text_, sizeof error_text_, "%s",
                  "the driver thread stopped (a plugin call did not return)");
    status_.store(static_cast<int>(DriverStatus::kStale), std::memory_order_release);
  }
  if (status_.load(std::memory_order_relaxed) == static_cast<int>(DriverStatus::kOk) && asked != answered) {
    // A RESET asked while this thread was already well again (an earlier one answered late).
    setpoint_live_ = false;
    recover_ok_.store(true, std::memory_order_relaxed);
    recovered_.store(asked, std::memory_order_release);
    return;
  }
  if (status_.load(std::memory_order_relaxed) != static_cast<int>(DriverStatus::kOk)) {
    if (asked == answered) return;  // faulted: nothing read or written until a recover()
    const bool ok = instance_.activate() && instance_.read(wallClockNs(), state_) == DriverStatus::kOk;
    if (ok) {
      states_.write(state_);
      setpoint_live_ = false;
      stall_seen_.store(false, std::memory_order_relaxed);
      status_.store(static_cast<int>(DriverStatus::kOk), std::memory_order_release);
    } else {
      std::snprintf(error_text_, sizeof error_text_, "%s", instance_.errorText().c_str());
    }
    recover_ok_.store(ok, std::memory_order_relaxed);
    recovered_.store(asked, std::memory_order_release);
    return;
  }
  const DriverStatus read = instance_.read(wallClockNs(), state_);
  if (read != DriverStatus::kOk) return latch(read);
  states_.write(state_);
  setpoints_.read(setpoint_);
  if (setpoint_.joint_count == 0 || setpoint_.generation != answered) return;  // none since the (re)start
  if (now_mono_ns - setpoint_.written_mono_ns > settings_.setpoint_max_age.count()) {
    if (setpoint_live_) expired_.fetch_add(1, std::memory_order_relaxed);  // the station's loop stopped
    setpoint_live_ = false;
    return;
  }
  // dt: the real time since the previous set-point, 0 for the first after a (re)start or a pause.
  const double dt_s = setpoint_live_ ? time::secondsBetween(last_write_mono_ns_, now_mono_ns) : 0.0;
  setpoint_live_ = true;
  last_write_mono_ns_ = now_mono_ns;
  const DriverStatus written = instance_.write(setpoint_.position.data(), setpoint_.joint_count, dt_s);
  if (written != DriverStatus::kOk) latch(written);
}

bool DriverThread::stalled() {
  if (!stalled_ && monotonicNs() - station_state_.stamp_ns > stall_after_ns_) {
    stalled_ = true;
    stall_seen_.store(true, std::memory_order_release);
  }
  return stalled_;
}

DriverStatus DriverThread::read(teleop_driver_state& state) {
  auto status = static_cast<DriverStatus>(status_.load(std::memory_order_acquire));
  if (status == DriverStatus::kOk) {
    states_.read(station_state_);
    if (stalled()) status = DriverStatus::kStale;
  } else if (stalled_) {
    status = DriverStatus::kStale;
  }
  state = station_state_;
  return status;
}

DriverStatus DriverThread::write(const double* position, std::uint32_t joint_count) {
  const auto status = static_cast<DriverStatus>(status_.load(std::memory_order_acquire));
  if (stalled_) return DriverStatus::kStale;
  if (status != DriverStatus::kOk) return status;
  if (joint_count > TELEOP_DRIVER_MAX_JOINTS) return DriverStatus::kWrongCount;
  for (std::uint32_t j = 0; j < joint_count; ++j) station_setpoint_.position[j] = position[j];
  station_setpoint_.joint_count = joint_count;
  station_setpoint_.written_mono_ns = monotonicNs();
  station_setpoint_.generation = generation_.load(std::memory_order_relaxed);
  setpoints_.write(station_setpoint_);
  return DriverStatus::kOk;
}

bool DriverThread::recover(std::chrono::nanoseconds timeout) {
  recover_timed_out_ = false;
  if (!stalled_ && status_.load(std::memory_order_acquire) == static_cast<int>(DriverStatus::kOk) &&
      recovered_.load(std::memory_order_acquire) == generation_.load(std::memory_order_relaxed))
    return true;
  const std::uint64_t asked = generation_.fetch_add(1, std::memory_order_acq_rel) + 1;
  const std::int64_t deadline = monotonicNs() + timeout.count();
  while (recovered_.load(std::memory_order_acquire) != asked) {
    if (monotonicNs() > deadline) {
      recover_timed_out_ = true;  // the thread may still answer; the next RESET sees its result
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const bool ok = recover_ok_.load(std::memory_order_relaxed);
  if (ok) {
    states_.read(station_state_);  // the measurement of the recovery: the stall clock starts again
    stalled_ = false;
  }
  return ok;
}

std::string DriverThread::errorText() const {
  if (recover_timed_out_) return "the driver thread did not answer the RESET in time";
  if (stalled_ && status_.load(std::memory_order_acquire) == static_cast<int>(DriverStatus::kOk))
    return "stale measurement: the driver thread gave none for " +
           std::to_string(stall_after_ns_ / 1'000'000) + " ms (a plugin call that does not return?)";
  return error_text_;
}

CycleTiming DriverThread::timing() const {
  CycleTiming timing;
  for (std::size_t b = 0; b < CycleTiming::kBins; ++b)
    timing.histogram[b] = histogram_[b].load(std::memory_order_relaxed);
  timing.cycles = cycles_.load(std::memory_order_relaxed);
  timing.missed = missed_.load(std::memory_order_relaxed);
  timing.lateness_max_ns = lateness_max_ns_.load(std::memory_order_relaxed);
  return timing;
}

}  // namespace teleop::driver
