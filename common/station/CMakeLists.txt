# What the station applications share at run time: message <-> Eigen conversions, input stream
# guards, the e-stop latch and operator channel, Status, fixed-rate loops, the driver set-up and
# the station's command line.
file(GLOB station_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_station ${station_sources})
add_library(teleop::station ALIAS teleop_station)
target_include_directories(teleop_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_station PUBLIC teleop::process teleop::transport teleop::config teleop::kinematics
                                            teleop::driver)
