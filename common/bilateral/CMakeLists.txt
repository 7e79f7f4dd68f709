# Bilateral teleoperation cores (docs/bilateral.md): the slave's contact environment, the
# time-domain passivity observer/controller of the communication channel, the bound and the gate
# on the force sent to the operator, the master device under a modelled hand. Eigen only, no I/O,
# no clock.
include(${CMAKE_CURRENT_LIST_DIR}/../teleop_layer.cmake)
teleop_layer(bilateral
  SOURCES src/contact_environment.cpp src/force_gate.cpp src/force_limiter.cpp src/master_device.cpp
          src/passivity_port.cpp src/ee_wrench.cpp
  LINKS Eigen3::Eigen teleop::kinematics)
