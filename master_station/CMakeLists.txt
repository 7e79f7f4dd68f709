# Master station: drivers in a library the tests use, and the process.
add_library(teleop_master_core sim_master_driver.cpp replay_master_driver.cpp)
add_library(teleop::master_core ALIAS teleop_master_core)
target_include_directories(teleop_master_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_master_core PUBLIC teleop::ik teleop::config)

# The station shell (a library, so that a test can build and drive it in one process).
add_library(teleop_master_station master_station.cpp)
add_library(teleop::master_station ALIAS teleop_master_station)
target_link_libraries(teleop_master_station PUBLIC teleop::master_core teleop::station)

add_executable(teleop-master main.cpp)
target_link_libraries(teleop-master PRIVATE teleop::master_station CLI11::CLI11)

add_executable(teleop-master-offline offline_main.cpp)
target_link_libraries(teleop-master-offline PRIVATE teleop::master_core CLI11::CLI11)
target_compile_definitions(teleop-master-offline PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
