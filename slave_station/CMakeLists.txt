# Slave station: the decisions (controller, sim driver) in a library the tests use, and the process.
add_library(teleop_slave_core slave_controller.cpp setpoint_limiter.cpp divergence_monitor.cpp ee_travel_budget.cpp
            breach_history.cpp bound_warnings.cpp sim_slave_driver.cpp kinematic_slave_driver.cpp)
add_library(teleop::slave_core ALIAS teleop_slave_core)
target_include_directories(teleop_slave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_slave_core PUBLIC teleop::ik teleop::config)

# The station shell (a library, so that a test can build and drive it in one process).
add_library(teleop_slave_station slave_station.cpp slave_drivers.cpp)
add_library(teleop::slave_station ALIAS teleop_slave_station)
target_link_libraries(teleop_slave_station PUBLIC teleop::slave_core teleop::station)

add_executable(teleop-slave main.cpp)
target_link_libraries(teleop-slave PRIVATE teleop::slave_station CLI11::CLI11)
