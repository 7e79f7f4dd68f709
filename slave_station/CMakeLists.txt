# Slave station: the decisions (controller) and the simulated arms in libraries the tests use,
# the built-in driver plugins, and the process.

# The controller's params, which the deployment's slave_station section derives from.
teleop_station_params(slave teleop::ik)

add_library(teleop_sim_arms sim_slave_driver.cpp kinematic_slave_driver.cpp)
target_include_directories(teleop_sim_arms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_sim_arms PUBLIC teleop::kinematics)

add_library(teleop_slave_core slave_controller.cpp setpoint_limiter.cpp divergence_monitor.cpp ee_travel_budget.cpp
            breach_history.cpp)
add_library(teleop::slave_core ALIAS teleop_slave_core)
target_include_directories(teleop_slave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_slave_core PUBLIC teleop::time teleop::ik teleop::slave_params teleop_sim_arms)

# The built-in driver plugins (docs/drivers.md): the simulated arms behind the plugin ABI, loaded
# by the station like any lab's driver, from <build>/lib/teleop/drivers.
foreach(arm sim kinematic)
  add_library(teleop_slave_${arm} MODULE plugins/${arm}_slave_plugin.cpp)
  target_link_libraries(teleop_slave_${arm} PRIVATE teleop_sim_arms teleop::driver_sdk teleop::config)
  set_target_properties(teleop_slave_${arm} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/teleop/drivers
                                                       CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()
# The arm behind a wire (teleop_slave_udp) is built in common/driver, with its master twin.

# The station shell (a library, so that a test can build and drive it in one process).
add_library(teleop_slave_station slave_station.cpp slave_drivers.cpp plugin_slave_driver.cpp bound_warnings.cpp)
add_library(teleop::slave_station ALIAS teleop_slave_station)
target_link_libraries(teleop_slave_station PUBLIC teleop::slave_core teleop::config teleop::station teleop::driver)
# The station loads its built-in drivers as plugins: they are built with it.
add_dependencies(teleop_slave_station teleop_slave_sim teleop_slave_kinematic teleop_slave_udp)

add_executable(teleop-slave main.cpp)
target_link_libraries(teleop-slave PRIVATE teleop::slave_station CLI11::CLI11)
