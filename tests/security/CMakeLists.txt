# DDS Security tests (docs/security.md): broken credentials stop a station at start-up with the
# file and reason named; uncredentialed and unpermitted participants get nothing in or out of the
# secured default deployment. Real station processes on a private DDS domain, the build tree's
# development PKI (deploy/security/CMakeLists.txt).
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE teleop::station CLI11::CLI11 nlohmann_json::nlohmann_json)

add_test(NAME security_access COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_security.py -v)
set_tests_properties(security_access PROPERTIES
  LABELS "security;integration"
  RUN_SERIAL TRUE
  TIMEOUT 240
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-slave>;TELEOP_PROBE=$<TARGET_FILE:security_probe>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local;TELEOP_SECURITY_DOMAIN=131")

# make_pki.sh itself: one command, reruns keep keys, --rotate / --rotate-ca, key modes, signatures.
add_test(NAME security_make_pki
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_pki_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/make_pki_test)
set_tests_properties(security_make_pki PROPERTIES LABELS security TIMEOUT 240)

# The shipped deployments' grants: production examples grant their own domain and stations only,
# the wide grant is in deployments that say purpose: development (tests/security/test_deployment_grants.py).
add_test(NAME security_deployment_grants COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_deployment_grants.py -v)
set_tests_properties(security_deployment_grants PROPERTIES LABELS security TIMEOUT 120
  ENVIRONMENT "TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
