# Mapper: its rules (MapperCore: clutch, anchoring, master timeout and jump checks) in a library
# the tests use, and the process (DDS glue).
add_library(teleop_mapper_core mapper_core.cpp)
add_library(teleop::mapper_core ALIAS teleop_mapper_core)
target_include_directories(teleop_mapper_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_mapper_core PUBLIC teleop::time teleop::mapping teleop::kinematics)

add_executable(teleop-mapper main.cpp mapper_node.cpp)
target_link_libraries(teleop-mapper PRIVATE teleop_mapper_core teleop::station teleop::mapping CLI11::CLI11)
