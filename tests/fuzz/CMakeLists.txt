# libFuzzer harnesses (configured only with -DTELEOP_FUZZ=ON and clang: see README.md and
# run_short.sh). The project's libraries they link are built with the same sanitizer and
# coverage flags, set by the top-level CMakeLists.txt.
set(config_harnesses fuzz_robot_config fuzz_deployment_config fuzz_scenario_config fuzz_master_constraints
                     fuzz_slave_ik_config)
set(network_harnesses fuzz_joint_state fuzz_cartesian_command fuzz_operator_command fuzz_station_status)
# The wire protocol of an arm behind UDP (docs/drivers.md).
set(wire_harnesses fuzz_wire_datagram)

foreach(harness ${config_harnesses} ${network_harnesses} ${wire_harnesses})
  add_executable(${harness} ${harness}.cpp)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${harness} PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
foreach(harness ${config_harnesses})
  target_link_libraries(${harness} PRIVATE teleop::config)
endforeach()
target_link_libraries(fuzz_deployment_config PRIVATE teleop::station)
foreach(harness ${network_harnesses})
  target_link_libraries(${harness} PRIVATE teleop::station teleop::transport teleop::mapping)
endforeach()

target_link_libraries(fuzz_wire_datagram PRIVATE teleop::driver_wire)

add_executable(fuzz_seed_writer fuzz_seed_writer.cpp)
target_link_libraries(fuzz_seed_writer PRIVATE teleop::idl)

add_custom_target(fuzz_harnesses DEPENDS ${config_harnesses} ${network_harnesses} ${wire_harnesses} fuzz_seed_writer)
