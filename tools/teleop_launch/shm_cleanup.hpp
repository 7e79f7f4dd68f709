#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace teleop::launch {

/// Removes the Fast DDS shared-memory port files of one DDS domain (fastrtps_port<N>, its _el
/// lock file and its sem.*_mutex, for every port N of the domain: 7400 + 250 d .. + 249) that no
/// running process maps. Fast DDS leaves some behind when participants of a domain exit close
/// together; `fastdds shm clean` does not see port files whose lock file is already gone.
/// Returns the number of files removed. Call only after every participant of the run is gone.
int removeUnusedPortFiles(std::uint32_t domain_id);

/// Removes the data-sharing files (fast_datasharing_<GUID prefix>_*) of writers of the given
/// processes that no running process maps: a station killed with SIGKILL leaves them. Octets 4
/// and 5 of a Fast DDS 2.9 GUID prefix are the low 16 bits of the writer's process id.
int removeUnusedDataSharingFiles(const std::vector<int>& pids);

/// The Fast DDS shared-memory files of one running process, as /dev/shm shows them now: every
/// fastrtps_* and fast_datasharing_* file it maps (/proc/PID/maps), each mapped port segment's
/// lock file and named mutex (fastrtps_port<N>_el, sem.fastrtps_port<N>_mutex), and the
/// data-sharing files named after its pid. teleop-launch records these in run.json while the
/// process runs, so what a station had is known after it was killed. Empty when it is gone.
std::set<std::string> shmFilesOfProcess(int pid);

/// The files in /dev/shm that carry the run's name by the naming rule: the port files of its DDS
/// domain (fastrtps_port<N>*, N in 7400 + 250 d .. + 249) and the data-sharing files of its
/// processes' pids, whether in use or not.
std::set<std::string> shmFilesOfRun(std::uint32_t domain_id, const std::vector<int>& pids);

/// Which of `names` are still in /dev/shm.
std::set<std::string> existingShmFiles(const std::set<std::string>& names);

}  // namespace teleop::launch
