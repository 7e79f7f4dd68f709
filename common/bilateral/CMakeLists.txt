# Bilateral teleoperation cores (docs/bilateral.md): the slave's contact environment, the
# time-domain passivity observer/controller of the communication channel, and the bound on the
# force sent to the operator. Eigen only, no I/O, no clock.
add_library(teleop_bilateral
  src/contact_environment.cpp
  src/force_gate.cpp
  src/force_limiter.cpp
  src/master_device.cpp
  src/passivity_port.cpp)
add_library(teleop::bilateral ALIAS teleop_bilateral)
target_include_directories(teleop_bilateral PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_bilateral PROPERTIES EXPORT_NAME bilateral)
target_link_libraries(teleop_bilateral PUBLIC Eigen3::Eigen)
