// teleop-driver-jitter: how regularly a driver's own thread (common/driver/driver_thread.hpp)
// keeps its period, with and without real-time settings, idle or beside CPU hogs. It runs a
// driver plugin (default: the kinematic Titan) on a DriverThread for a while, writes it a moving
// set-point from the main thread as a station loop would, and reports how late the thread woke
// for its cycles (percentiles, maximum, missed periods). bench/driver_jitter/run.sh runs the
// matrix of docs/benchmarks_driver.md.
#include <sched.h>
#include <sys/mman.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/driver/driver_plugin.hpp"
#include "teleop/driver/driver_thread.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/station/driver_setup.hpp"

namespace {

struct Options {
  std::string robot_file;
  std::string plugin = "teleop_slave_kinematic";
  double rate_hz = teleop::process::declaredDefault("deployment", "slave_station.driver_thread", "rate_hz");
  double seconds = 10.0;
  double station_rate_hz = teleop::process::declaredDefault("deployment", "slave_station", "rate_hz");
  int priority = 0;
  std::vector<int> cpus;
  bool lock_memory = false;
  int load = 0;
  std::string json_file;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-driver-jitter: the wake-up lateness of a driver plugin's own thread at its rate (a "
      "station-like "
      "loop writing set-points beside it), with or without SCHED_FIFO, idle or beside CPU hogs"};
  Options o;
  teleop::process::addFileOption(app, "--robot", o.robot_file, "robot file of the arm the plugin drives")
      ->required();
  app.add_option("--plugin", o.plugin, "driver plugin name or path")->capture_default_str();
  app.add_option("--rate-hz", o.rate_hz, "the driver thread's rate (slave_station.driver_thread.rate_hz)")
      ->capture_default_str()
      ->check(teleop::process::declaredRange("deployment", "slave_station.driver_thread", "rate_hz"));
  app.add_option("--seconds", o.seconds, "how long to run")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--station-rate-hz", o.station_rate_hz,
                 "rate of the set-point writes from the main thread (slave_station.rate_hz)")
      ->capture_default_str()
      ->check(teleop::process::declaredRange("deployment", "slave_station", "rate_hz"));
  app.add_option("--priority", o.priority, "SCHED_FIFO priority of the driver thread (0: normal scheduling)")
      ->capture_default_str()
      ->check(teleop::process::declaredRange("deployment", "slave_station.driver_thread", "priority"));
  app.add_option("--cpus", o.cpus, "CPUs the driver thread may run on (default any)")
      ->check(CLI::Range(0, 1023));
  app.add_flag("--lock-memory", o.lock_memory, "mlockall before the run");
  app.add_option("--load", o.load, "busy threads at normal priority competing for the CPUs")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  app.add_option("--json", o.json_file, "also write the result as JSON to this file");
  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;

  try {
    const teleop::config::RobotConfig robot = teleop::config::loadRobotConfig(o.robot_file);
    const teleop::config::SlaveStationConfig declared_slave;  // the declared driver call bounds
    teleop::driver::DriverInstance instance(
        teleop::driver::DriverPlugin::load(o.plugin, teleop::driver::driverSearchPath()),
        teleop::station::driverSetupOf(robot, o.rate_hz, declared_slave.driver_max_age,
                                       declared_slave.driver_max_call));
    teleop_driver_state first{};
    instance.start(first);
    std::vector<std::string> warnings;
    if (o.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
      warnings.push_back(std::string("mlockall: ") + std::strerror(errno));

    std::atomic<bool> stop_load{false};
    std::vector<std::thread> hogs;
    for (int i = 0; i < o.load; ++i) {
      hogs.emplace_back([&stop_load] {
        volatile std::uint64_t spin = 0;
        while (!stop_load.load(std::memory_order_relaxed)) spin = spin + 1;
      });
    }

    teleop::driver::DriverThreadSettings settings;
    settings.rate_hz = o.rate_hz;
    settings.priority = o.priority;
    settings.cpus = o.cpus;
    settings.setpoint_max_age = std::chrono::milliseconds(200);
    std::vector<double> q(first.position, first.position + first.joint_count);
    std::uint64_t faults = 0;
    teleop::driver::CycleTiming timing;
    std::uint64_t expired = 0;
    {
      teleop::driver::DriverThread thread(instance, first, settings);
      for (const std::string& w : thread.warnings()) warnings.push_back(w);
      const auto period = std::chrono::duration<double>(1.0 / o.station_rate_hz);
      const auto start = std::chrono::steady_clock::now();
      auto next = start;
      std::int64_t last_report_s = 0;
      teleop_driver_state state{};
      while (true) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (t >= o.seconds) break;
        // A slow swing of the first joint: 0.05 rad at 0.5 Hz, well inside any arm's limits.
        std::vector<double> target = q;
        target[0] = q[0] + 0.05 * std::sin(2 * M_PI * 0.5 * t);
        if (thread.write(target.data(), static_cast<std::uint32_t>(target.size())) !=
                teleop::driver::DriverStatus::kOk ||
            thread.read(state) != teleop::driver::DriverStatus::kOk) {
          ++faults;
          std::fprintf(stderr, "teleop-driver-jitter: driver fault: %s\n", thread.errorText().c_str());
          break;
        }
        if (static_cast<std::int64_t>(t) > last_report_s) {  // progress, once a second
          last_report_s = static_cast<std::int64_t>(t);
          std::fprintf(stderr, "\r%lld/%.0f s", static_cast<long long>(last_report_s), o.seconds);
        }
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
      }
      std::fprintf(stderr, "\n");
      timing = thread.timing();
      expired = thread.expiredSetpoints();
    }
    stop_load = true;
    for (auto& hog : hogs) hog.join();

    utsname host{};
    uname(&host);
    const auto us = [](std::int64_t ns) { return static_cast<double>(ns) * 1e-3; };
    nlohmann::json result = {{"plugin", o.plugin},
                             {"rate_hz", o.rate_hz},
                             {"seconds", o.seconds},
                             {"priority", o.priority},
                             {"cpus", o.cpus},
                             {"lock_memory", o.lock_memory},
                             {"load_threads", o.load},
                             {"cores", std::thread::hardware_concurrency()},
                             {"kernel", std::string(host.release)},
                             {"cycles", timing.cycles},
                             {"missed_periods", timing.missed},
                             {"late_p50_us_at_most", us(timing.percentileNs(0.5))},
                             {"late_p99_us_at_most", us(timing.percentileNs(0.99))},
                             {"late_p999_us_at_most", us(timing.percentileNs(0.999))},
                             {"late_max_us", us(timing.lateness_max_ns)},
                             {"histogram_log2_us", timing.histogram},
                             {"expired_setpoints", expired},
                             {"driver_faults", faults},
                             {"warnings", warnings}};
    std::printf(
        "%s at %.0f Hz, priority %d, %d load threads, %.1f s: %llu cycles, late p50 <= %.0f us, p99 <= %.0f "
        "us, p99.9 <= %.0f us, max %.1f us, %llu periods missed%s\n",
        o.plugin.c_str(), o.rate_hz, o.priority, o.load, o.seconds,
        static_cast<unsigned long long>(timing.cycles), us(timing.percentileNs(0.5)),
        us(timing.percentileNs(0.99)), us(timing.percentileNs(0.999)), us(timing.lateness_max_ns),
        static_cast<unsigned long long>(timing.missed), faults ? ", DRIVER FAULT" : "");
    for (const std::string& w : warnings) std::printf("warning: %s\n", w.c_str());
    if (!o.json_file.empty()) std::ofstream(o.json_file) << result.dump(2) << "\n";
    return faults ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-driver-jitter: %s\n", e.what());
    return 2;
  }
}
