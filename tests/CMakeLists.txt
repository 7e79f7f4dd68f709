# Driver plugins that fail on purpose (tests/support/driver_plugins), for the loader's and the
# station's tests: built into build/test_drivers.
set(TELEOP_TEST_DRIVER_DIR ${CMAKE_BINARY_DIR}/test_drivers)
foreach(plugin faulty_arm wrong_abi no_entry incomplete)
  add_library(teleop_test_${plugin} MODULE support/driver_plugins/${plugin}_plugin.cpp)
  target_link_libraries(teleop_test_${plugin} PRIVATE teleop::driver_sdk)
  set_target_properties(teleop_test_${plugin} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TELEOP_TEST_DRIVER_DIR})
endforeach()

# Unit tests: one executable per file tests/unit/<name>_test.cpp, linked with every library.
include(GoogleTest)
file(GLOB unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(test_source ${unit_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE teleop::kinematics teleop::ik teleop::mapping teleop::config
                        teleop::transport teleop::process teleop::station teleop::console teleop::slave_core teleop::master_core teleop::mapper_core
                        teleop::slave_station teleop::master_station teleop::mapper_node teleop::driver teleop::driver_wire
                        teleop_ros2_conversion teleop::bilateral teleop_bilateral_loop GTest::gtest_main)
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${test_name} PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  TELEOP_TEST_DRIVER_DIR="${TELEOP_TEST_DRIVER_DIR}")
  add_dependencies(${test_name} teleop_test_faulty_arm teleop_test_wrong_abi teleop_test_no_entry teleop_test_incomplete)
  # A GTEST_SKIP shows as skipped in ctest, not as passed.
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 30 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# docs/architecture.md: the station cores include no DDS, transport, station or message headers,
# and config only where listed as issue 22's remaining debt.
add_test(NAME core_layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/core_layering_test.py ${PROJECT_SOURCE_DIR})

# teleop-kin urdf: check_urdf accepts both arms' URDF, whose own chain matches teleop-kin fk to 1e-9.
add_test(NAME teleop_kin_urdf COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/urdf_test.py
                                      $<TARGET_FILE:teleop-kin> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/urdf)
set_tests_properties(teleop_kin_urdf PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Command-line tools, run as a user runs them.
add_test(NAME teleop_kin_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/teleop_kin_cli_test.sh $<TARGET_FILE:teleop-kin> ${PROJECT_SOURCE_DIR})
# docs/parameters.md is generated from the parameter table; this fails (and says how to
# regenerate) when it is not current.
add_test(NAME parameters_doc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/parameters_doc_test.sh $<TARGET_FILE:teleop-params> ${PROJECT_SOURCE_DIR})
# The shared-memory clean-up scripts use: unused port files of a domain go, mapped ones stay.
add_test(NAME shm_clean_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/shm_clean_test.sh $<TARGET_FILE:teleop-shm-clean>)

# The latency benchmark's tools (bench/latency), built here too so that their tests run with the
# others; with TELEOP_BUILD_BENCHMARKS bench/ has built them already.
if(NOT TARGET teleop_dds_pingpong)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/latency ${CMAKE_BINARY_DIR}/bench_latency_tools)
endif()
# teleop_dds_pingpong as run_latency.sh runs it: a plain chain and the system's data flow.
add_test(NAME pingpong_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pingpong_cli_test.sh $<TARGET_FILE:teleop_dds_pingpong>
                                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pingpong_cli)
set_tests_properties(pingpong_cli PROPERTIES TIMEOUT 120 LABELS integration)

# bench/targets.py: the performance targets judged met or missed from a run's numbers.
add_test(NAME bench_targets COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/targets_test.py)

# libFuzzer harnesses (tests/fuzz/README.md): the test builds them with clang-14 in their own tree
# (build/fuzz, nothing of it in the normal build) and runs each for a few seconds; SKIPPED when
# clang-14 or its libFuzzer runtime is missing. The first build instruments every library and
# takes minutes; later runs are incremental.
add_test(NAME fuzz_short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_short.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz)
# RESOURCE_LOCK cpu_heavy: never beside the browser tests (tests/viewer), whose page renders on the CPU.
set_tests_properties(fuzz_short PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 3600 LABELS fuzz RESOURCE_LOCK cpu_heavy)

# Multi-process loopback runs (teleop-launch), judged from their recordings.
add_subdirectory(integration)
add_subdirectory(ros2)

# DDS Security: credential errors, uncredentialed and unpermitted participants.
add_subdirectory(security)
# Hostile-input runs: a foreign DDS participant attacks the running system (issue 9).
add_subdirectory(hostile)

# The report's analysis, on synthetic recordings with known errors.
add_test(NAME report_analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.py)
set_tests_properties(report_analysis PROPERTIES TIMEOUT 300 LABELS report
                     ENVIRONMENT TELEOP_REPORT_EXE=${CMAKE_BINARY_DIR}/bin/teleop-report)
# The one Python percentile rule (the C++ one: tests/unit/percentile_test.cpp).
add_test(NAME report_percentile COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_percentile.py)
set_tests_properties(report_percentile PROPERTIES LABELS report)
# The chapter 6 start searches (tools/ch6_start_search.py: master start and obstacle centre;
# tools/ch6_slave_start_search.py: the Titan start) on small grids.
add_test(NAME ch6_start_search_cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/ch6_start_search_test.py
                                           ${PROJECT_SOURCE_DIR} $<TARGET_FILE:teleop-master-offline>)
set_tests_properties(ch6_start_search_cli PROPERTIES LABELS report TIMEOUT 120)
# The chapter 6 figures come from quiet runs: a stalled run is told apart and refused.
add_test(NAME report_master_clock COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_master_clock.py)
set_tests_properties(report_master_clock PROPERTIES LABELS report TIMEOUT 120)

# Network-namespace tests (root only; skipped otherwise): tests/netns/CMakeLists.txt.
add_subdirectory(netns)
# teleopctl as an operator runs it, no station running: help, usage errors, unconfirmed commands
# name the stations, the deployment found without --config.
add_test(NAME teleopctl_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/teleopctl_cli_test.sh $<TARGET_FILE:teleopctl>
                                    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/teleopctl_cli)
set_tests_properties(teleopctl_cli PROPERTIES TIMEOUT 120 ENVIRONMENT "TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local")

# The installable package: staged install, the example driver built out of tree against it and
# run behind the installed stations, the .deb and lintian (docs/packaging.md).
add_test(NAME package_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/package_test.sh ${CMAKE_BINARY_DIR}
                                      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package 211)
set_tests_properties(package_install PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS integration RUN_SERIAL TRUE)

# teleop-driver-jitter runs a driver thread and reports its cycles (the numbers themselves are a
# benchmark: bench/driver_jitter/run.sh, docs/benchmarks_driver.md).
add_test(NAME driver_jitter_cli COMMAND teleop-driver-jitter --robot ${PROJECT_SOURCE_DIR}/config/robots/titan.yaml --seconds 1)
set_tests_properties(driver_jitter_cli PROPERTIES PASS_REGULAR_EXPRESSION "at 1000 Hz, priority 0, 0 load threads, 1.0 s: [1-9][0-9]* cycles")
