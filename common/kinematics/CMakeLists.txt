# D-H chain kinematics: Eigen only, no I/O, no allocation in the per-cycle functions.
add_library(teleop_kinematics
  src/chain_model.cpp
  src/forward_kinematics.cpp
  src/jacobian.cpp
  src/joint_step.cpp
  src/pose_error.cpp
  src/rigid_transform.cpp)
add_library(teleop::kinematics ALIAS teleop_kinematics)
target_include_directories(teleop_kinematics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_kinematics PROPERTIES EXPORT_NAME kinematics)
target_link_libraries(teleop_kinematics PUBLIC Eigen3::Eigen)
