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
  TIMEOUT 420
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-slave>;TELEOP_PROBE=$<TARGET_FILE:security_probe>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local;TELEOP_PKI_CA_DIR=${TELEOP_PKI_ROOT}/local_ca;TELEOP_SECURITY_DOMAIN=131")

# Revocation with real processes: a station with a certificate revoked by make_pki.sh --rotate is
# heard by no peer; the current one is (tests/security/test_revocation.py). Domain 186.
add_test(NAME security_revocation COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_revocation.py -v)
set_tests_properties(security_revocation PROPERTIES
  LABELS "security;integration"
  RUN_SERIAL TRUE
  TIMEOUT 240
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-slave>;TELEOP_PROBE=$<TARGET_FILE:security_probe>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_REVOCATION_DOMAIN=186")

# Permissions valid in every time zone: a slave and an observer with TZ west and east of UTC
# (tests/security/test_timezones.py). Domain 187. Exit 77 without the zone files.
add_test(NAME security_timezones COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_timezones.py -v)
set_tests_properties(security_timezones PROPERTIES
  LABELS "security;integration"
  RUN_SERIAL TRUE
  TIMEOUT 240
  SKIP_RETURN_CODE 77
  ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-slave>;TELEOP_PROBE=$<TARGET_FILE:security_probe>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_TZ_DOMAIN=187")

# The shipped deployments' grants: production examples grant their own domain and stations only,
# the wide grant is in deployments that say purpose: development (tests/security/test_deployment_grants.py).
add_test(NAME security_deployment_grants COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_deployment_grants.py -v)
set_tests_properties(security_deployment_grants PROPERTIES LABELS security TIMEOUT 120
  ENVIRONMENT "TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# make_pki.sh itself: one command, reruns keep keys, --rotate / --rotate-ca, key modes, signatures.
add_test(NAME security_make_pki
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_pki_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/make_pki_test)
set_tests_properties(security_make_pki PROPERTIES LABELS security TIMEOUT 240)

# The governance rules a station requires (transport::checkGovernanceRules) and how it reads a
# permissions date (transport::permissionsTime): GoogleTest, no DDS.
include(GoogleTest)
add_executable(governance_rules_test governance_rules_test.cpp)
target_link_libraries(governance_rules_test PRIVATE teleop::transport GTest::gtest_main)
gtest_discover_tests(governance_rules_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS security)
