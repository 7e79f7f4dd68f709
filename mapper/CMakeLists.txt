# Mapper process.
add_executable(teleop-mapper main.cpp mapper_node.cpp)
target_link_libraries(teleop-mapper PRIVATE teleop::station teleop::mapping CLI11::CLI11)
