# The tools' side of a running system (teleopctl, teleop-launch, teleop-view, teleop-ros2-mirror):
# operator commands and their confirmation by every station, the stations and streams a
# deployment has, silence watches, and the words of the Status enums.
file(GLOB console_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_console ${console_sources})
add_library(teleop::console ALIAS teleop_console)
target_include_directories(teleop_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_console PUBLIC teleop::station teleop::process)
