# Master station: drivers in a library the tests use, and the process.
add_library(teleop_master_core sim_master_driver.cpp replay_master_driver.cpp)
add_library(teleop::master_core ALIAS teleop_master_core)
target_include_directories(teleop_master_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_master_core PUBLIC teleop::ik teleop::config)

add_executable(teleop-master main.cpp master_station.cpp)
target_link_libraries(teleop-master PRIVATE teleop::master_core teleop::station CLI11::CLI11)

add_executable(teleop-master-offline offline_main.cpp)
target_link_libraries(teleop-master-offline PRIVATE teleop::master_core CLI11::CLI11)
target_compile_definitions(teleop-master-offline PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
