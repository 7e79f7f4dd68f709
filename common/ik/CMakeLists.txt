# Inverse kinematics: slave solvers (pinv, DLS, transpose, singularity-robust) and the master's
# constrained closed-loop IK (extended Jacobian). Eigen only, no I/O.
file(GLOB ik_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_ik ${ik_sources})
add_library(teleop::ik ALIAS teleop_ik)
target_include_directories(teleop_ik PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_ik PROPERTIES EXPORT_NAME ik)
target_link_libraries(teleop_ik PUBLIC teleop::kinematics)
