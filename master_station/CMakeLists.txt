# Master station: drivers in a library the tests use, the built-in driver plugins, and the process.

# The sim driver's scripted motion, which a scenario file derives from.
teleop_station_params(master Eigen3::Eigen)

add_library(teleop_master_core sim_master_driver.cpp replay_master_driver.cpp)
add_library(teleop::master_core ALIAS teleop_master_core)
target_include_directories(teleop_master_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_master_core PUBLIC teleop::time teleop::ik teleop::bilateral teleop::master_params)

# The built-in driver plugins (docs/drivers.md): the scripted master arms behind the plugin ABI,
# loaded by the station like a master device's driver, from <build>/lib/teleop/drivers.
foreach(arm sim replay)
  add_library(teleop_master_${arm} MODULE plugins/${arm}_master_plugin.cpp)
  target_link_libraries(teleop_master_${arm} PRIVATE teleop_master_core teleop::config teleop::driver_sdk)
  set_target_properties(teleop_master_${arm} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/teleop/drivers
                                                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()

# The station shell (a library, so that a test can build and drive it in one process).
add_library(teleop_master_station master_station.cpp master_drivers.cpp plugin_master_driver.cpp)
add_library(teleop::master_station ALIAS teleop_master_station)
target_link_libraries(teleop_master_station PUBLIC teleop::master_core teleop::config teleop::station teleop::driver)
add_dependencies(teleop_master_station teleop_master_sim teleop_master_replay teleop_master_udp)

add_executable(teleop-master main.cpp)
target_link_libraries(teleop-master PRIVATE teleop::master_station CLI11::CLI11)

add_executable(teleop-master-offline offline_main.cpp)
target_link_libraries(teleop-master-offline PRIVATE teleop::master_core teleop::config CLI11::CLI11)
target_compile_definitions(teleop-master-offline PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
