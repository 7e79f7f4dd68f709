#pragma once
#include <sched.h>

#include <string>
#include <vector>

namespace teleop::driver {

/// The CPU set of a list of CPU indices (each 0..1023), for sched_setaffinity or
/// pthread_setaffinity_np, and the list as text ("0,2") for the messages that say it was not
/// applied. Set-up only.
inline cpu_set_t cpuSetOf(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int cpu : cpus) CPU_SET(static_cast<std::size_t>(cpu), &set);
  return set;
}

inline std::string cpuListText(const std::vector<int>& cpus) {
  std::string list;
  for (const int cpu : cpus) list += (list.empty() ? "" : ",") + std::to_string(cpu);
  return list;
}

}  // namespace teleop::driver
