# Mapper: its rules (MapperCore: clutch, anchoring, master timeout and jump checks) in a library
# the tests use, and the process (DDS glue).

# The core's params, which the deployment's mapper section derives from.
teleop_station_params(mapper teleop::mapping)

add_library(teleop_mapper_core mapper_core.cpp)
add_library(teleop::mapper_core ALIAS teleop_mapper_core)
target_include_directories(teleop_mapper_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_mapper_core PUBLIC teleop::time teleop::mapping teleop::kinematics teleop::mapper_params)

# The station shell (a library, so that a test can build and drive it in one process).
add_library(teleop_mapper_node mapper_node.cpp)
add_library(teleop::mapper_node ALIAS teleop_mapper_node)
target_link_libraries(teleop_mapper_node PUBLIC teleop_mapper_core teleop::station teleop::mapping)

add_executable(teleop-mapper main.cpp)
target_link_libraries(teleop-mapper PRIVATE teleop::mapper_node CLI11::CLI11)
