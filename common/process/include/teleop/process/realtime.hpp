#pragma once
#include <string>
#include <vector>

#include "teleop/config/deployment_config.hpp"

namespace teleop::process {

/// Applies a station's real-time settings to the calling thread and the threads it starts later
/// (call it before the station joins DDS, so the DDS threads inherit them): SCHED_FIFO at
/// `priority`, the CPU set, mlockall. Each setting the process may not use (no CAP_SYS_NICE or
/// RLIMIT_RTPRIO, a CPU that does not exist, RLIMIT_MEMLOCK) is left out; the returned lines
/// say which and why, for the station to log as warnings. Set-up only.
std::vector<std::string> applyRealtime(const config::RealtimeSettings& settings);

}  // namespace teleop::process
