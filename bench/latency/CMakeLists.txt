# End-to-end latency benchmarks: the raw Fast DDS baseline (teleop_dds_pingpong) and the
# per-slave latency probe (teleop_slave_latency_probe). See docs/benchmarks_latency.md.
#
# Three ways in:
#  - from bench/CMakeLists.txt inside the full project (teleop::transport exists): targets only;
#  - on its own, `cmake -S bench/latency -B DIR` (what run_latency.sh does): it builds the whole
#    system as a subproject, so DIR/bin holds teleop-launch, the stations and these tools;
#  - from bench/ built standalone (kinematics layers only, no transport): skipped.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(teleop_latency_bench LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  get_filename_component(TELEOP_LATENCY_TREE ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  # The system itself, without its tests, and without bench/ (which would add this folder again).
  set(TELEOP_BUILD_TESTS OFF)
  set(TELEOP_BUILD_BENCHMARKS OFF)
  add_subdirectory(${TELEOP_LATENCY_TREE} ${CMAKE_BINARY_DIR}/teleop)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
else()
  get_filename_component(TELEOP_LATENCY_TREE ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  if(NOT TARGET teleop::transport OR NOT TARGET teleop::station)
    message(STATUS "bench/latency: no teleop::transport target in this build; latency tools skipped")
    return()
  endif()
endif()

if(TARGET teleop_dds_pingpong)
  return()
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(teleop_latency_stats STATIC latency_stats.cpp)
target_include_directories(teleop_latency_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teleop_latency_stats PUBLIC nlohmann_json::nlohmann_json teleop::station)

add_executable(teleop_dds_pingpong dds_pingpong.cpp)
target_link_libraries(teleop_dds_pingpong PRIVATE teleop_latency_stats teleop::station teleop::transport
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(teleop_dds_pingpong PRIVATE TELEOP_SOURCE_DIR="${TELEOP_LATENCY_TREE}")

add_executable(teleop_slave_latency_probe slave_latency_probe.cpp)
target_link_libraries(teleop_slave_latency_probe PRIVATE teleop_latency_stats teleop::station teleop::transport
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(teleop_slave_latency_probe PRIVATE TELEOP_SOURCE_DIR="${TELEOP_LATENCY_TREE}")
