# Cartesian space position mapping step (eqs 4.2-4.3, indexing, clutch): Eigen only, no I/O.
add_library(teleop_mapping
  src/cartesian_mapper.cpp
  src/cspm_step.cpp
  src/mapping_params.cpp
  src/mapping_status.cpp)
add_library(teleop::mapping ALIAS teleop_mapping)
target_include_directories(teleop_mapping PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_mapping PROPERTIES EXPORT_NAME mapping)
target_link_libraries(teleop_mapping PUBLIC teleop::kinematics)
