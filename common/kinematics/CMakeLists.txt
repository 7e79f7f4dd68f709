# D-H chain kinematics: Eigen only, no I/O, no allocation in the per-cycle functions.
include(${CMAKE_CURRENT_LIST_DIR}/../teleop_layer.cmake)
teleop_layer(kinematics
  SOURCES src/chain_model.cpp src/forward_kinematics.cpp src/jacobian.cpp src/joint_step.cpp src/pose_error.cpp
          src/rigid_transform.cpp
  LINKS Eigen3::Eigen)
