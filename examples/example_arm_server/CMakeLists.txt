# An example robot-side arm server built outside the project's tree, against the installed
# package (the config reader, the wire protocol, the kinematics):
#   cmake -S examples/example_arm_server -B /tmp/server -DCMAKE_PREFIX_PATH=<teleop install prefix>
#   cmake --build /tmp/server      # -> example_arm_server ROBOT_FILE PORT [SECONDS]
# The slave station drives it with the teleop_slave_udp plugin (docs/drivers.md "The wire").
cmake_minimum_required(VERSION 3.16)
project(example_arm_server LANGUAGES CXX)

find_package(teleop 0.1 REQUIRED)

add_executable(example_arm_server example_arm_server.cpp)
target_link_libraries(example_arm_server PRIVATE teleop::config teleop::driver_wire teleop::kinematics)
set_target_properties(example_arm_server PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(example_arm_server PRIVATE -Wall -Wextra)
