# Cartesian space position mapping step (eqs 4.2-4.3, indexing, clutch): Eigen only, no I/O.
include(${CMAKE_CURRENT_LIST_DIR}/../teleop_layer.cmake)
teleop_layer(mapping
  SOURCES src/cartesian_mapper.cpp src/cspm_step.cpp src/mapping_params.cpp src/mapping_status.cpp
  LINKS teleop::kinematics)
