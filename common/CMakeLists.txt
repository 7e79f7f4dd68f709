# Libraries, one-way layers (each links only the ones named before it):
#   time                           seconds <-> durations (header only, std only)
#   words                          the one word table of each config enum, read both ways (header only, std only)
#   kinematics                     D-H chains, FK, Jacobians (Eigen only)
#   ik, mapping       <- kinematics  the solvers; the CSPM step
#   bilateral                      contact, force bounds, time-domain passivity (Eigen only)
#   driver                         the driver plugin C ABI, its loader and thread (std, libdl, threads)
#   params (<station>/include, transport/params)  what each core and the impairment take (header only)
#   config            <- ik, mapping, driver, params  the files into those params structs (yaml-cpp, no DDS)
#   transport                      Fast DDS participants, topics, QoS, security (no config types)
#   process           <- config, transport  what every process does alike: command line, logging, signals
#   station           <- process        what the station applications share at run time
#   console           <- station        the tools' side of a running system: operator commands, watches
add_subdirectory(time)
add_subdirectory(words)
add_subdirectory(kinematics)
foreach(layer ik mapping bilateral driver config transport process station console)
  add_subdirectory(${layer})
endforeach()
