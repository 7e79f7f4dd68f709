# The bilateral loop model (wall_loop.hpp) and teleop-bilateral-wall, the wall-contact benchmark
# of docs/bilateral.md: contact at round-trip delays with the passivity controllers off and on.
add_library(teleop_bilateral_loop STATIC wall_loop.cpp)
target_include_directories(teleop_bilateral_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_bilateral_loop PUBLIC teleop::bilateral)

add_executable(teleop-bilateral-wall wall_contact_main.cpp)
target_link_libraries(teleop-bilateral-wall PRIVATE teleop_bilateral_loop CLI11::CLI11 nlohmann_json::nlohmann_json)
