# Inverse kinematics: slave solvers (pinv, DLS, transpose, singularity-robust) and the master's
# constrained closed-loop IK (extended Jacobian). Eigen only, no I/O.
file(GLOB ik_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
include(${CMAKE_CURRENT_LIST_DIR}/../teleop_layer.cmake)
teleop_layer(ik SOURCES ${ik_sources} LINKS teleop::kinematics teleop::words)
