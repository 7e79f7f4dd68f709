#pragma once
#include <cstdint>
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

}  // namespace teleop::launch
