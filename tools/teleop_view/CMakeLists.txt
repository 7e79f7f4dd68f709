# teleop-view (docs/viewer.md): the C++ observer and server, and the page bundled from npm.
find_package(Boost 1.74 QUIET)
if(NOT Boost_FOUND)
  message(STATUS "teleop-view: skipped (Boost.Beast not found: Debian package libboost-dev, deploy/install_deps.sh)")
  set(TELEOP_VIEW_ENABLED OFF CACHE INTERNAL "teleop-view is built (tests/viewer)")
  return()
endif()
find_program(TELEOP_NODE node)
find_program(TELEOP_NPM npm)
if(NOT TELEOP_NODE OR NOT TELEOP_NPM)
  message(STATUS "teleop-view: skipped (node or npm not found: Debian packages nodejs npm, deploy/install_deps.sh); "
                 "its tests show as skipped")
  set(TELEOP_VIEW_ENABLED OFF CACHE INTERNAL "teleop-view is built (tests/viewer)")
  return()
endif()
set(TELEOP_VIEW_ENABLED ON CACHE INTERNAL "teleop-view is built (tests/viewer)")

find_package(Threads REQUIRED)
add_executable(teleop-view main.cpp csv_table.cpp recording.cpp replay_clock.cpp live_observer.cpp
                           scene_description.cpp view_frame.cpp web_server.cpp access_policy.cpp
                           control_message.cpp incident_log.cpp static_files.cpp)
target_link_libraries(teleop-view PRIVATE teleop::console CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers
                                          Threads::Threads)
target_compile_definitions(teleop-view PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The page: npm ci against the committed lock file (only when node_modules is older than the
# lock file), then esbuild bundles src/ with three.js into BUILD/share/teleop-view. Offline once
# node_modules is there; no CDN at run time.
set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_out ${CMAKE_BINARY_DIR}/share/teleop-view)
set(npm_stamp ${web_src}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${TELEOP_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${web_src}
  DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
  COMMENT "teleop-view: npm ci (tools/teleop_view/web/package-lock.json)")
file(GLOB web_sources CONFIGURE_DEPENDS ${web_src}/src/*.js ${web_src}/index.html ${web_src}/style.css)
add_custom_command(
  OUTPUT ${web_out}/bundle.js ${web_out}/index.html ${web_out}/style.css
  COMMAND ${TELEOP_NODE} ${web_src}/build.mjs ${web_out}
  WORKING_DIRECTORY ${web_src}
  DEPENDS ${npm_stamp} ${web_src}/build.mjs ${web_sources}
  COMMENT "teleop-view: bundling the page into ${web_out}")
add_custom_target(teleop-view-web ALL DEPENDS ${web_out}/bundle.js ${web_out}/index.html)
add_dependencies(teleop-view teleop-view-web)
