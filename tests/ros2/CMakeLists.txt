# The ROS 2 mirror's interop test (docs/ros2.md): a Cyclone DDS subscriber built from the
# ROS-2-style IDL receives every mirrored topic, and a ROS 2 serializer (npm's
# @foxglove/rosmsg2-serialization, bundled with teleop-mcap) decodes and re-encodes each payload
# byte for byte. Without Cyclone DDS (cyclonedds-dev, cyclonedds-tools) or node the test shows
# as skipped.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)  # Cyclone DDS is a C library; idlc writes C
  idlc_generate(TARGET teleop_ros2_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/ros2/Ros2StandardMessages.idl)
  add_executable(cyclone-ros2-subscriber cyclone_ros2_subscriber.c)
  target_link_libraries(cyclone-ros2-subscriber PRIVATE teleop_ros2_cyclone_types CycloneDDS::ddsc m)
  set(cyclone_subscriber $<TARGET_FILE:cyclone-ros2-subscriber>)
else()
  message(STATUS "Cyclone DDS not found: the ROS 2 mirror's interop test will show as skipped")
  set(cyclone_subscriber "")
endif()

# teleop_ros2_test(NAME SYSTEM_DOMAIN ROS2_DOMAIN CLASS...): classes of test_ros2_mirror.py.
function(teleop_ros2_test name system_domain ros2_domain)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_mirror.py -v ${ARGN})
  set_tests_properties(${name} PROPERTIES
    LABELS integration
    RUN_SERIAL TRUE
    TIMEOUT 240
    SKIP_RETURN_CODE 77
    ENVIRONMENT "TELEOP_BIN_DIR=$<TARGET_FILE_DIR:teleop-launch>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELEOP_ITEST_DOMAIN=${system_domain};TELEOP_ROS2_DOMAIN=${ros2_domain};TELEOP_ITEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs;TELEOP_PKI_DIR=${TELEOP_PKI_ROOT}/local;TELEOP_CYCLONE_SUBSCRIBER=${cyclone_subscriber};TELEOP_CDR_CHECK=${CMAKE_BINARY_DIR}/share/teleop-mcap/ros2_cdr_check.cjs")
endfunction()
teleop_ros2_test(integration_ros2_mirror 194 195 Ros2MirrorOfADemo MirrorWritesNothingToTheSystem)
# With force feedback: the wrench topics as WrenchStamped.
teleop_ros2_test(integration_ros2_mirror_force 100 101 Ros2MirrorOfAContact)
