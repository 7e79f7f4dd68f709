# teleop-view (docs/viewer.md): label viewer. The FK check runs under node; the browser tests
# drive Debian's /usr/bin/chromium with puppeteer-core (from the page's npm ci) and exit 77
# (skipped) without it. Without node/npm the viewer is not built and every test here is skipped.
# The hostile-client tests (test_web_access.py: issue 21 item 6; test_web_robustness.py: item 7)
# start the real teleop-view on a replay (no DDS, no browser) and talk to it over raw sockets:
# one ctest per property, each running unittest classes of one file (viewer_web_test below).
set(viewer_tests viewer_fk viewer_replay viewer_force viewer_live viewer_silence viewer_host_origin viewer_message_limits viewer_no_absolute_paths
                 viewer_token viewer_accept_errors viewer_connection_cap viewer_file_names viewer_slow_clients)
if(NOT TELEOP_VIEW_ENABLED)
  foreach(name ${viewer_tests})
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIP: teleop-view not built (no node/npm or Boost)")
    set_tests_properties(${name} PROPERTIES LABELS viewer SKIP_REGULAR_EXPRESSION "SKIP:")
  endforeach()
  return()
endif()

add_test(NAME viewer_fk
         COMMAND ${TELEOP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/fk_test.mjs $<TARGET_FILE:teleop-view> $<TARGET_FILE:teleop-kin>
                 ${PROJECT_SOURCE_DIR}/config/deployments/local.yaml 60)
set_tests_properties(viewer_fk PROPERTIES LABELS viewer TIMEOUT 120 RESOURCE_LOCK cpu_heavy)

add_test(NAME viewer_replay
         COMMAND ${TELEOP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.mjs $<TARGET_FILE:teleop-view>
                 ${PROJECT_SOURCE_DIR}/tests/data/recordings/viewer_short
                 ${PROJECT_SOURCE_DIR}/tests/data/recordings/viewer_malformed
                 ${CMAKE_CURRENT_BINARY_DIR}/viewer_replay.png)
set_tests_properties(viewer_replay PROPERTIES LABELS viewer TIMEOUT 420 SKIP_RETURN_CODE 77 RESOURCE_LOCK cpu_heavy)

# Force feedback: the forces of a wall recording as arrows at both EEs (tests/viewer/force_test.mjs).
add_test(NAME viewer_force
         COMMAND ${TELEOP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/force_test.mjs $<TARGET_FILE:teleop-view>
                 ${PROJECT_SOURCE_DIR}/tests/data/recordings/viewer_contact
                 ${PROJECT_SOURCE_DIR}/tests/data/recordings/viewer_short)
set_tests_properties(viewer_force PROPERTIES LABELS viewer TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK cpu_heavy)

# Live: a loopback run (teleop-launch, tests/integration/launch_harness.py) with two viewers
# attached (one page, two WebSocket clients, one dropped mid-run). Domain 12 (+
# TELEOP_TEST_DOMAIN_OFFSET): no other test uses it.
add_test(NAME viewer_live COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_live.py -v)
set_tests_properties(viewer_live PROPERTIES
  LABELS viewer RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=12;TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs;TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local;TELEOP_NODE=${TELEOP_NODE}")

# Silence and rejoin: a viewer started before the stations on the secured local deployment says
# which stations it has not heard (page and log), re-creates its participant, then draws the run,
# and says so again once the stations stop. Domain 13 (+ TELEOP_TEST_DOMAIN_OFFSET).
add_test(NAME viewer_silence COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_silence.py -v)
set_tests_properties(viewer_silence PROPERTIES
  LABELS viewer RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=13;TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs;TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local;TELEOP_NODE=${TELEOP_NODE}")

function(viewer_web_test name script)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} -v ${ARGN})
  set_tests_properties(${name} PROPERTIES
    LABELS viewer TIMEOUT 120
    ENVIRONMENT "TELEOP_VIEW_EXE=$<TARGET_FILE:teleop-view>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_VIEW_WEB_DIR=${CMAKE_BINARY_DIR}/share/teleop-view")
endfunction()
viewer_web_test(viewer_host_origin test_web_access.py HostAndOrigin RefusalLog AllowOrigin)
viewer_web_test(viewer_message_limits test_web_access.py MessageLimits)
viewer_web_test(viewer_no_absolute_paths test_web_access.py NoAbsolutePaths)
viewer_web_test(viewer_token test_web_access.py Token)
viewer_web_test(viewer_accept_errors test_web_robustness.py AcceptErrors)
viewer_web_test(viewer_connection_cap test_web_robustness.py ConnectionCap)
viewer_web_test(viewer_file_names test_web_robustness.py FileNames)
viewer_web_test(viewer_slow_clients test_web_robustness.py SlowClients)
