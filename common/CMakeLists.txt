# Libraries, one-way layers (each links only the ones named before it):
#   time                           seconds <-> durations (header only, std only)
#   kinematics                     D-H chains, FK, Jacobians (Eigen only)
#   ik, mapping       <- kinematics  the solvers; the CSPM step
#   driver                         the driver plugin C ABI, its loader and thread (std, libdl, threads)
#   config            <- ik, mapping, driver  the files into those layers' params structs (yaml-cpp, no DDS)
#   transport                      Fast DDS participants, topics, QoS, security (no config types)
#   station           <- config, transport  what the station applications share
add_subdirectory(time)
add_subdirectory(kinematics)
foreach(layer ik mapping driver config transport station)
  add_subdirectory(${layer})
endforeach()
