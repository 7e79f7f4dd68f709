# The driver plugin interface: the C ABI a driver plugin implements (driver_api.h, C only), the
# station's loader and lifecycle around it, and the wire protocol of an arm behind UDP
# (docs/drivers.md). No Eigen, config or DDS.
include(GNUInstallDirs)

# The SDK a plugin is written against: the C header only.
add_library(teleop_driver_sdk INTERFACE)
add_library(teleop::driver_sdk ALIAS teleop_driver_sdk)
target_include_directories(teleop_driver_sdk INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_driver_sdk PROPERTIES EXPORT_NAME driver_sdk)

add_library(teleop_driver src/driver_plugin.cpp src/driver_thread.cpp)
add_library(teleop::driver ALIAS teleop_driver)
set_target_properties(teleop_driver PROPERTIES EXPORT_NAME driver)
find_package(Threads REQUIRED)
target_link_libraries(teleop_driver PUBLIC teleop_driver_sdk teleop::time ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(teleop_driver
                           PRIVATE TELEOP_INSTALLED_DRIVER_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/teleop/drivers")

# The wire protocol between a wire driver and its robot-side process.
add_library(teleop_driver_wire src/wire_protocol.cpp src/udp_socket.cpp)
add_library(teleop::driver_wire ALIAS teleop_driver_wire)
target_link_libraries(teleop_driver_wire PUBLIC teleop_driver_sdk)
set_target_properties(teleop_driver_wire PROPERTIES EXPORT_NAME driver_wire)

# The arm (teleop_slave_udp) or master device (teleop_master_udp) behind a wire: one plugin, built
# under both names, talking UDP to a robot-side process such as teleop-robot-sim.
foreach(station slave master)
  add_library(teleop_${station}_udp MODULE plugins/udp_plugin.cpp)
  target_link_libraries(teleop_${station}_udp PRIVATE teleop_driver_wire)
  set_target_properties(teleop_${station}_udp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/teleop/drivers
                                                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()
