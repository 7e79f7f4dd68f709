# What every process of the system (stations and tools) does the same way: its command line,
# logging, signals, real-time settings, and the deployment's transport section as a
# TransportConfig.
find_package(spdlog REQUIRED)
file(GLOB process_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_process ${process_sources})
add_library(teleop::process ALIAS teleop_process)
target_include_directories(teleop_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_process PUBLIC teleop::transport teleop::config spdlog::spdlog CLI11::CLI11)
