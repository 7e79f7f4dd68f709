# teleop-mcap (docs/ros2.md): a recording as MCAP in the ros2 profile, written with the pinned npm
# libraries @mcap/core and @foxglove/rosmsg2-serialization (Debian has no C++ MCAP library).
# npm ci against the committed lock file, esbuild bundles it into BUILD/share/teleop-mcap (teleop_mcap.cjs, and
# ros2_cdr_check.cjs for the ROS 2 mirror's test), and
# BUILD/bin/teleop-mcap runs it with node. Without node or npm it is not built and its test skips.
find_program(TELEOP_NODE node)
find_program(TELEOP_NPM npm)
if(NOT TELEOP_NODE OR NOT TELEOP_NPM)
  message(STATUS "teleop-mcap: skipped (node or npm not found: Debian packages nodejs npm, deploy/install_deps.sh)")
  return()
endif()
set(mcap_src ${CMAKE_CURRENT_SOURCE_DIR})
set(mcap_out ${CMAKE_BINARY_DIR}/share/teleop-mcap)
set(mcap_bundle ${mcap_out}/teleop_mcap.cjs ${mcap_out}/ros2_cdr_check.cjs)
set(mcap_stamp ${mcap_src}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${mcap_stamp}
  COMMAND ${TELEOP_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${mcap_src}
  DEPENDS ${mcap_src}/package.json ${mcap_src}/package-lock.json
  COMMENT "teleop-mcap: npm ci (tools/teleop_mcap/package-lock.json)")
add_custom_command(
  OUTPUT ${mcap_bundle}
  COMMAND ${TELEOP_NODE} ${mcap_src}/build.mjs ${mcap_out}
  WORKING_DIRECTORY ${mcap_src}
  DEPENDS ${mcap_stamp} ${mcap_src}/build.mjs ${mcap_src}/teleop_mcap.mjs ${mcap_src}/ros2_messages.mjs
          ${mcap_src}/ros2_cdr_check.mjs ${mcap_src}/urdf_tf.mjs ${PROJECT_SOURCE_DIR}/config/parameters.json
  COMMENT "teleop-mcap: bundling into ${mcap_out}")
add_custom_target(teleop-mcap ALL DEPENDS ${mcap_bundle})
add_dependencies(teleop-mcap teleop-kin)  # TF and robot_description come from teleop-kin urdf
configure_file(teleop-mcap.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/teleop-mcap @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
