#include "teleop/process/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "teleop/driver/cpu_set.hpp"

namespace teleop::process {

std::vector<std::string> applyRealtime(const config::RealtimeSettings& settings) {
  std::vector<std::string> warnings;
  if (!settings.cpus.empty()) {
    const cpu_set_t set = driver::cpuSetOf(settings.cpus);
    if (sched_setaffinity(0, sizeof(set), &set) != 0) {
      warnings.push_back("realtime.cpus [" + driver::cpuListText(settings.cpus) + "] not applied (" +
                         std::strerror(errno) + "): the process runs on any CPU");
    }
  }
  if (settings.priority > 0) {
    sched_param param{};
    param.sched_priority = settings.priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      warnings.push_back(
          "realtime.priority " + std::to_string(settings.priority) +
          " not applied (SCHED_FIFO: " + std::strerror(errno) +
          "; needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least the priority): normal scheduling");
    }
  }
  if (settings.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("realtime.lock_memory not applied (mlockall: ") + std::strerror(errno) +
                       "; needs CAP_IPC_LOCK or a large enough RLIMIT_MEMLOCK): pages may be swapped out");
  }
  return warnings;
}

}  // namespace teleop::process
