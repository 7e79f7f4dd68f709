#include "teleop/process/logging.hpp"

#include <spdlog/async.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "teleop/transport/utc_time_zone.hpp"

namespace teleop::process {

void initLogging(const std::string& process_name) {
  // The process runs in UTC from its first log line on: a secured participant needs it anyway
  // (Fast DDS reads permission dates as local time, utc_time_zone.hpp), and the clock times of
  // every station's log then agree with each other and with the permissions and certificates.
  transport::useUtcTimeZone();
  spdlog::init_thread_pool(kLogQueueLines, 1);
  auto logger = std::make_shared<spdlog::async_logger>(
      process_name, std::make_shared<spdlog::sinks::stderr_color_sink_mt>(), spdlog::thread_pool(),
      spdlog::async_overflow_policy::overrun_oldest);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  const char* level = std::getenv("TELEOP_LOG_LEVEL");
  logger->set_level(level != nullptr ? spdlog::level::from_str(level) : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void finishLogging() { spdlog::shutdown(); }

}  // namespace teleop::process
