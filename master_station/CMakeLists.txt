# Master station: drivers in a library the tests use, and the process.
add_library(teleop_master_core sim_master_driver.cpp replay_master_driver.cpp)
add_library(teleop::master_core ALIAS teleop_master_core)
target_include_directories(teleop_master_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_master_core PUBLIC teleop::ik teleop::config)

add_executable(teleop-master main.cpp master_station.cpp)
target_link_libraries(teleop-master PRIVATE teleop::master_core teleop::station CLI11::CLI11)
