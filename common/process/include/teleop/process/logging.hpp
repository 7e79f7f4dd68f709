#pragma once
#include <cstddef>
#include <string>

namespace teleop::process {

/// Lines the logger keeps while stderr's reader does not take them.
inline constexpr std::size_t kLogQueueLines = 8192;

/// Sets up the process's logger: "[time] [name] [level] message" on stderr, the time in UTC (the
/// process's time zone is made UTC first: transport::useUtcTimeZone). Level from the
/// TELEOP_LOG_LEVEL environment variable (trace, debug, info, warn, error), info by default.
/// Stations log at set-up, on state changes and in periodic summaries, never per cycle.
///
/// Lines are written by a thread of the logger's own: a line logged in a station's loop (a state
/// change) never waits for whoever reads stderr (a full pipe, a stalled journal, a frozen disk).
/// While the reader is stuck, lines queue up (kLogQueueLines); beyond that the oldest are dropped.
void initLogging(const std::string& process_name);

/// Writes what is still queued, then stops the logger's thread: call before the process exits
/// (lines logged after it are lost). Waits for stderr's reader.
void finishLogging();

}  // namespace teleop::process
