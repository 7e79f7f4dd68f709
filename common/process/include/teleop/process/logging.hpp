#pragma once
#include <string>

namespace teleop::process {

/// Sets up the process's logger: "[time] [name] [level] message" on stderr, the time in UTC (the
/// process's time zone is made UTC first: transport::useUtcTimeZone). Level from the
/// TELEOP_LOG_LEVEL environment variable (trace, debug, info, warn, error), info by default.
/// Stations log at set-up, on state changes and in periodic summaries, never per cycle.
void initLogging(const std::string& process_name);

}  // namespace teleop::process
