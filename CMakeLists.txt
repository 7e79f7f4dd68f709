cmake_minimum_required(VERSION 3.25)
project(teleop VERSION 0.1.0 LANGUAGES CXX)

# Cartesian space position mapping teleoperation (WAM master -> Titan II slave) over Fast DDS.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TELEOP_BUILD_TESTS "Build the unit and integration tests" ON)
option(TELEOP_STRICT "Treat warnings as errors" OFF)
option(TELEOP_BUILD_BENCHMARKS "Build the benchmarks (bench/: kinematics against KDL, latency)" OFF)
# A separate build directory for the libFuzzer harnesses (tests/fuzz/), with clang:
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DTELEOP_FUZZ=ON -DTELEOP_BUILD_TESTS=OFF
# tests/fuzz/run_short.sh does this from the test suite.
option(TELEOP_FUZZ "Build the libFuzzer harnesses (clang only); every library gets ASan, UBSan and coverage" OFF)

# Position-independent everywhere: driver plugins (shared objects) link the static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(TELEOP_STRICT)
  add_compile_options(-Werror)
endif()

if(TELEOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TELEOP_FUZZ=ON needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# A station's params (header only, <station>/include): what its core takes, below config, which
# derives the deployment's (or a scenario's) section from it, so every default is stated once.
function(teleop_station_params station)
  add_library(teleop_${station}_params INTERFACE)
  add_library(teleop::${station}_params ALIAS teleop_${station}_params)
  target_include_directories(teleop_${station}_params INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                                $<INSTALL_INTERFACE:include>)
  set_target_properties(teleop_${station}_params PROPERTIES EXPORT_NAME ${station}_params)
  target_link_libraries(teleop_${station}_params INTERFACE ${ARGN})
endfunction()

add_subdirectory(common)
foreach(station master_station mapper slave_station)
  add_subdirectory(${station})
endforeach()
add_subdirectory(tools)
# The bilateral loop model and its wall-contact benchmark (docs/bilateral.md): small, always built.
add_subdirectory(bench/bilateral)
# Build-tree development PKIs for the secured default deployments (docs/security.md).
add_subdirectory(deploy/security)

# cmake --install, find_package(teleop), pkg-config, CPack .deb (docs/packaging.md).
include(deploy/package/install.cmake)

if(TELEOP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(TELEOP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TELEOP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  # teleop-view's tests (label viewer), beside its own folder in tools/teleop_view.
  add_subdirectory(tests/viewer)
endif()
