#pragma once
#include <cstdint>

namespace teleop::launch {

/// Removes the Fast DDS shared-memory port files of one DDS domain (fastrtps_port<N>, its _el
/// lock file and its sem.*_mutex, for every port N of the domain: 7400 + 250 d .. + 249) that no
/// running process maps. Fast DDS leaves some behind when participants of a domain exit close
/// together; `fastdds shm clean` does not see port files whose lock file is already gone.
/// Returns the number of files removed. Call only after every participant of the run is gone.
int removeUnusedPortFiles(std::uint32_t domain_id);

}  // namespace teleop::launch
