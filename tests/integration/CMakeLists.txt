# Multi-process loopback tests: teleop-launch runs the three stations as separate processes on
# this host, each test on its own DDS domain id (so ctest -j runs do not see each other), and the
# Python test judges the recording (tests/integration/test_loopback.py). Select them with
# `ctest -L integration`. Python: Debian's /usr/bin/python3 (numpy, as tools/report needs).
set(TELEOP_ITEST_PYTHON /usr/bin/python3)
set(TELEOP_ITEST_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_loopback.py)

# teleop_run_test(TEST_NAME SCRIPT CLASS DOMAIN_ID [TIMEOUT]): one test class of a Python test
# script of this folder (empty CLASS: the whole script), one run on its own DDS domain.
function(teleop_run_test test_name script test_class domain_id)
  set(timeout 150)  # a run is 7-10 s of scenario plus start-up and shutdown; the harness stops a hung run at 60 s
  if(ARGC GREATER 4)
    set(timeout ${ARGV4})
  endif()
  add_test(NAME ${test_name} COMMAND ${TELEOP_ITEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} -v ${test_class})
  set_tests_properties(${test_name} PROPERTIES
    LABELS integration
    # One at a time: each run keeps three stations and a recorder busy on a 2-core machine, and
    # the no-lost-sample and latency checks should not measure a neighbour's load.
    RUN_SERIAL TRUE
    TIMEOUT ${timeout}
    # A skipped test exits with this code (launch_harness.unittest_main): ctest shows it skipped.
    SKIP_RETURN_CODE 77
    ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=${domain_id};TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs;TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local")
endfunction()

# One test class of test_loopback.py (multi-process loopback runs).
function(teleop_integration_test name test_class domain_id)
  teleop_run_test(integration_${name} test_loopback.py ${test_class} ${domain_id})
endfunction()

# One test class of test_launcher.py (the launcher itself).
function(teleop_launcher_test name test_class domain_id)
  teleop_run_test(integration_${name} test_launcher.py ${test_class} ${domain_id})
endfunction()

# One test class of test_chapter6.py.
function(teleop_chapter6_test name test_class domain_id)
  teleop_run_test(integration_ch6_${name} test_chapter6.py ${test_class} ${domain_id})
endfunction()

teleop_integration_test(tracking_jvlc_plus_z TrackingJvlcPlusZ 120)
teleop_integration_test(tracking_demo TrackingDemo 121)
teleop_integration_test(tracking_titan_dls_xz TrackingTitanDlsXz 122)
teleop_integration_test(scaled_rotated ScaledRotated 123)
teleop_integration_test(jvlc_plus_x JvlcPlusX 124)
teleop_integration_test(clutch Clutch 125)
teleop_integration_test(timeout Timeout 126)
teleop_integration_test(startup_failure StartupFailure 127)
teleop_integration_test(mapper_restart MapperRestart 128)
teleop_integration_test(master_restart MasterRestart 129)
teleop_integration_test(slave_restart SlaveRestart 130)
# The launcher itself (tests/integration/test_launcher.py): killed mid-run, --station-env, the
# recorder's rejoin.
teleop_launcher_test(launcher_killed LauncherKilled 146)
teleop_launcher_test(station_env_faketime StationEnvFaketime 147)
teleop_launcher_test(start_again_when_not_ready StartAgainWhenNotReady 148)
teleop_launcher_test(sign_protection SignProtection 149)
teleop_launcher_test(recorder_rejoins RecorderRejoins 157)
# Chapter 6 reproduced (tests/integration/test_chapter6.py): constraints engage and hold, no jolt.
teleop_chapter6_test(jla_minus_x JlaMinusX 151)
teleop_chapter6_test(jla_plus_y JlaPlusY 152)
teleop_chapter6_test(obstacle_plus_z ObstaclePlusZ 153)
teleop_chapter6_test(jvlc_plus_z JvlcPlusZ 154)
teleop_chapter6_test(jvlc_plus_x_ch6 JvlcPlusX 155)
teleop_chapter6_test(titan_kinematic TitanKinematic 156)

# A slave arm behind a driver plugin that fails (tests/integration/test_driver_faults.py).
teleop_run_test(integration_driver_fault test_driver_faults.py ArmFaultMidRun 158)
teleop_run_test(integration_driver_startup_failures test_driver_faults.py StartUpFailures 159)
foreach(t integration_driver_fault integration_driver_startup_failures)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "TELEOP_TEST_DRIVER_DIR=${CMAKE_BINARY_DIR}/test_drivers")
endforeach()

# The Titan behind a wire (tests/integration/test_wire_robot.py): teleop-robot-sim and the UDP
# driver plugin; the robot killed and restarted elsewhere; an impaired link.
teleop_run_test(integration_wire_robot_killed test_wire_robot.py RobotKilledAndRestarted 163)
teleop_run_test(integration_wire_impaired test_wire_robot.py ImpairedLink 164)
teleop_run_test(integration_wire_master_device test_wire_robot.py MasterDeviceOnTheWire 192)
# A recording as MCAP, read back with the test's own MCAP and CDR reader (tests/integration/test_mcap.py).
teleop_run_test(integration_mcap test_mcap.py McapOfADemo 193)
teleop_run_test(integration_mcap_contact test_mcap.py McapOfAContact 223)
# Force feedback through the stations (tests/integration/test_force_feedback.py): a wall felt,
# the bounds, the e-stop, the channel's passivity.
teleop_run_test(integration_force_feedback_passivity test_force_feedback.py ContactWithPassivity 220)
teleop_run_test(integration_force_feedback_no_passivity test_force_feedback.py ContactWithoutPassivity 221)
teleop_run_test(integration_force_feedback_mapper_killed test_force_feedback.py MapperKilledWhilePressing 222)

# Operator commands against the running system (tests/integration/test_operator_safety.py): an
# e-stop confirmed by every station, latches no history or clock can clear.
teleop_run_test(integration_estop_confirmed test_operator_safety.py EstopConfirmed 160)
teleop_run_test(integration_estop_history_mapper_restart test_operator_safety.py EstopHistoryMapperRestart 161)
teleop_run_test(integration_estop_clock_ahead_slave_restart test_operator_safety.py EstopClockAheadSlaveRestart 162)
teleop_run_test(integration_estop_frozen_state_disk test_operator_safety.py EstopWithAFrozenStateDisk 232)
teleop_run_test(integration_estop_stalled_log_reader test_operator_safety.py EstopWithAStalledLogReader 93)

# The slave follows the arm that is there (tests/integration/test_slave_safety.py): a sim arm
# started displaced is never moved without command; a jammed joint faults the station until RESET.
teleop_run_test(integration_slave_safety_displaced test_slave_safety.py DisplacedStart 180)
teleop_run_test(integration_slave_safety_jammed test_slave_safety.py JammedJoint 181)

# Restarts are heard again (tests/integration/test_restart_recovery.py, docs/restart_recovery.md):
# each station killed and started again 5 times, every restart heard and hearing within 2 s, the
# others undisturbed; the shared-memory profile's restarted mapper on ports new to every writer.
# One test per station and deployment (open, secured) and the shared-memory mapper. The 50-cycle
# version is the benchmark bench/restart/run.sh. Serial runs, one domain.
foreach(station master mapper slave)
  string(SUBSTRING ${station} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${station} 1 -1 rest)
  teleop_run_test(integration_restart_${station}_open test_restart_recovery.py Restart${first}${rest} 200 240)
  teleop_run_test(integration_restart_${station}_secured test_restart_recovery.py Restart${first}${rest}Secured 200 240)
endforeach()
teleop_run_test(integration_restart_mapper_shm test_restart_recovery.py RestartMapperSharedMemory 200 240)
