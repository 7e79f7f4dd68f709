# Slave station: the decisions (controller, sim driver) in a library the tests use, and the process.
add_library(teleop_slave_core slave_controller.cpp setpoint_limiter.cpp divergence_monitor.cpp ee_travel_budget.cpp
            breach_history.cpp bound_warnings.cpp sim_slave_driver.cpp kinematic_slave_driver.cpp)
add_library(teleop::slave_core ALIAS teleop_slave_core)
target_include_directories(teleop_slave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_slave_core PUBLIC teleop::ik teleop::config)

add_executable(teleop-slave main.cpp slave_station.cpp)
target_link_libraries(teleop-slave PRIVATE teleop::slave_core teleop::station CLI11::CLI11)
