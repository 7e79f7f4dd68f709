# Hostile-input tests (issue 9): teleop-launch runs the system, teleop-hostile attacks it from a
# foreign DDS participant at a scripted time, and the Python test judges the recording
# (tests/hostile/test_hostile.py). Select them with `ctest -L hostile`.
set(TELEOP_HOSTILE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile.py)

# teleop_hostile_test(NAME CLASS DOMAIN_ID): one test class of test_hostile.py, one run.
function(teleop_hostile_test name test_class domain_id)
  add_test(NAME hostile_${name} COMMAND /usr/bin/python3 ${TELEOP_HOSTILE_SCRIPT} -v ${test_class})
  set_tests_properties(hostile_${name} PROPERTIES
    LABELS "integration;hostile"
    # One at a time, as the integration runs: the velocity and speed checks should not measure a
    # neighbour's load.
    RUN_SERIAL TRUE
    # A run is 9.5 s of scenario, the attack and start-up and shutdown; the harness stops a hung
    # run at 90 s.
    TIMEOUT 180
    SKIP_RETURN_CODE 77
    ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=${domain_id};TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs")
endfunction()

teleop_hostile_test(far_target FarTarget 131)
teleop_hostile_test(rotated_target RotatedTarget 132)
teleop_hostile_test(flood CommandFlood 133)
teleop_hostile_test(scale_extremes ScaleExtremes 134)
teleop_hostile_test(estop_other_station EstopStormOtherStation 135)
teleop_hostile_test(estop_scale EstopStormScale 136)
teleop_hostile_test(estop_engage EstopStormEngage 137)
teleop_hostile_test(estop_slave_restart EstopSlaveRestart 138)
teleop_hostile_test(forged_status ForgedStatus 139)
teleop_hostile_test(second_master SecondMaster 140)
teleop_hostile_test(lockout SeqTimeLockout 141)
teleop_hostile_test(future FutureTimestamps 142)
teleop_hostile_test(writer_restart WriterRestart 143)
teleop_hostile_test(clock_step ClockStepOnSlave 144)
teleop_hostile_test(nan_command NanCommand 145)
teleop_hostile_test(forged_force ForgedForce 230)

# Faulty peers that hold valid credentials (issue 20, item 8; tests/hostile/test_credentialed.py):
# the secured system attacked by teleop-hostile with a mapper or console identity of its PKI.
# teleop_credentialed_test(NAME CLASS DOMAIN_ID [PKI]): PKI of the build tree (default local).
function(teleop_credentialed_test name test_class domain_id)
  set(pki local)
  if(ARGC GREATER 3)
    set(pki ${ARGV3})
  endif()
  add_test(NAME hostile_${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_credentialed.py -v ${test_class})
  set_tests_properties(hostile_${name} PROPERTIES
    LABELS "integration;hostile;security" RUN_SERIAL TRUE TIMEOUT 180 SKIP_RETURN_CODE 77
    ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=${domain_id};TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs;TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/${pki}")
endfunction()

teleop_credentialed_test(cred_alternate_100hz Alternate100Hz 165)
teleop_credentialed_test(cred_alternate_1khz Alternate1kHz 166)
teleop_credentialed_test(cred_hold_resume HoldResume 167)
teleop_credentialed_test(cred_drift Drift 168)
teleop_credentialed_test(cred_replay Replay 169)
teleop_credentialed_test(cred_console_vanishes ConsoleVanishes 170)
teleop_credentialed_test(cred_impostor_slave ImpostorSlave 171 bench_growth)
