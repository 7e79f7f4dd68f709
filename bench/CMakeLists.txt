# Kinematics benchmarks against Orocos KDL (Google Benchmark). See bench/README.md.
# Built from the top level with -DTELEOP_BUILD_BENCHMARKS=ON, or on its own with
# `cmake -S bench -B <dir>` (it then builds the kinematics, ik, mapping and config libraries itself).

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(teleop_bench LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  get_filename_component(TELEOP_TREE ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
  # Layers in dependency order (config links ik and mapping when they exist).
  foreach(layer kinematics ik mapping config)
    add_subdirectory(${TELEOP_TREE}/common/${layer} ${CMAKE_BINARY_DIR}/common/${layer})
  endforeach()
  enable_testing()
else()
  get_filename_component(TELEOP_TREE ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
endif()

find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_library(TELEOP_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} REQUIRED)

add_executable(teleop_kinematics_bench
  kinematics_bench_main.cpp
  bench_data.cpp
  kdl_chain.cpp
  fk_jacobian_bench.cpp
  ik_bench.cpp
  cycle_bench.cpp
  growth_bench.cpp)
target_include_directories(teleop_kinematics_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# KDL's headers are third-party: keep their warnings out of ours.
target_include_directories(teleop_kinematics_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(teleop_kinematics_bench PRIVATE
  teleop::kinematics teleop::ik teleop::mapping teleop::config
  benchmark::benchmark ${TELEOP_KDL_LIBRARY})
target_compile_definitions(teleop_kinematics_bench PRIVATE TELEOP_SOURCE_DIR="${TELEOP_TREE}")

# Correctness only (project FK/Jacobian == KDL's to 1e-9): no test here depends on a time.
if(TELEOP_BUILD_TESTS OR CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  add_test(NAME kinematics_bench_agreement COMMAND teleop_kinematics_bench --check_only)
endif()

# End-to-end latency against raw Fast DDS (needs the whole system; skips itself otherwise).
add_subdirectory(latency)
