# What `cmake --install` puts where, the exported CMake package and pkg-config file a driver
# author builds against, and the Debian package (cpack -G DEB). docs/packaging.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The programs and the built-in driver plugins (where the stations look: <bin>/../lib/teleop/drivers).
install(TARGETS teleop-master teleop-mapper teleop-slave teleop-launch teleopctl teleop-robot-sim teleop-kin
                teleop-params teleop-shm-clean teleop-master-offline teleop-ros2-mirror
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS teleop_slave_sim teleop_slave_kinematic teleop_slave_udp teleop_master_sim teleop_master_replay
                teleop_master_udp
        LIBRARY DESTINATION lib/teleop/drivers COMPONENT runtime)
# Robot files, deployments, scenarios, QoS profiles: the deployments name each other and the
# robots by relative paths, so the tree is installed whole.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/teleop/config COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/package/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/teleop
        COMPONENT runtime)

# Man pages from each program's --help (help2man), and the Debian changelog, compressed as
# Debian wants them (gzip -9n: no name or time stamp, so the package is reproducible).
find_program(TELEOP_HELP2MAN help2man)
find_program(TELEOP_GZIP gzip REQUIRED)
set(teleop_programs teleop-master teleop-mapper teleop-slave teleop-launch teleopctl teleop-robot-sim teleop-kin
                    teleop-params teleop-shm-clean teleop-master-offline teleop-ros2-mirror)
set(teleop_doc_files ${CMAKE_BINARY_DIR}/package/changelog.gz)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/package/changelog.gz
                   COMMAND ${TELEOP_GZIP} -9nc ${PROJECT_SOURCE_DIR}/deploy/package/changelog >
                           ${CMAKE_BINARY_DIR}/package/changelog.gz
                   DEPENDS ${PROJECT_SOURCE_DIR}/deploy/package/changelog VERBATIM)
set(teleop_man_pages)
if(TELEOP_HELP2MAN)
  foreach(program ${teleop_programs})
    set(page ${CMAKE_BINARY_DIR}/package/man/${program}.1.gz)
    add_custom_command(OUTPUT ${page}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/package/man
                       COMMAND sh -c "${TELEOP_HELP2MAN} -N --no-discard-stderr --version-string=${PROJECT_VERSION} \
                                      --name='Cartesian space teleoperation over DDS (see /usr/share/doc/teleop)' $<TARGET_FILE:${program}> | \
                                      ${TELEOP_GZIP} -9n > ${page}"
                       DEPENDS ${program} VERBATIM)
    list(APPEND teleop_man_pages ${page})
  endforeach()
  install(FILES ${teleop_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no man pages in the install (deploy/install_deps.sh installs it)")
endif()
add_custom_target(teleop_package_docs ALL DEPENDS ${teleop_doc_files} ${teleop_man_pages})
install(FILES ${teleop_doc_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/teleop COMPONENT runtime)

# The SDK: the driver plugin C header, the wire protocol (a robot-side process speaks it), the
# driver loader and its thread, the kinematics (Eigen), the IK and mapping layers, the config
# readers (robot, deployment and scenario files; yaml-cpp) and the generated IDL types (Fast
# DDS), as static libraries with their headers and an exported CMake package.
install(TARGETS teleop_driver_sdk teleop_driver_wire teleop_driver teleop_time teleop_words teleop_kinematics teleop_ik teleop_mapping teleop_bilateral
                teleop_transport_params teleop_master_params teleop_slave_params teleop_mapper_params teleop_config teleop_idl EXPORT teleopTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/driver/include/ ${PROJECT_SOURCE_DIR}/common/kinematics/include/
                  ${PROJECT_SOURCE_DIR}/common/time/include/ ${PROJECT_SOURCE_DIR}/common/words/include/
                  ${PROJECT_SOURCE_DIR}/common/ik/include/
                  ${PROJECT_SOURCE_DIR}/common/mapping/include/ ${PROJECT_SOURCE_DIR}/common/bilateral/include/
                  ${PROJECT_SOURCE_DIR}/common/config/include/
                  ${PROJECT_SOURCE_DIR}/common/transport/params/include/ ${PROJECT_SOURCE_DIR}/master_station/include/
                  ${PROJECT_SOURCE_DIR}/slave_station/include/
                  ${PROJECT_SOURCE_DIR}/mapper/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(DIRECTORY ${CMAKE_BINARY_DIR}/idl/generated/teleop/msg/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/teleop/msg
        COMPONENT sdk FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/teleop/idl COMPONENT sdk
        FILES_MATCHING PATTERN "*.idl")
set(TELEOP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/teleop)
install(EXPORT teleopTargets NAMESPACE teleop:: DESTINATION ${TELEOP_CMAKE_DIR} COMPONENT sdk)
configure_package_config_file(${PROJECT_SOURCE_DIR}/deploy/package/teleopConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/teleopConfig.cmake INSTALL_DESTINATION ${TELEOP_CMAKE_DIR})
# 0.x: a minor version may change the driver ABI (TELEOP_DRIVER_ABI_VERSION says which).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/teleopConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/teleopConfig.cmake ${CMAKE_BINARY_DIR}/package/teleopConfigVersion.cmake
        DESTINATION ${TELEOP_CMAKE_DIR} COMPONENT sdk)
# ../.. from lib/pkgconfig, ../../.. from lib/<triplet>/pkgconfig.
file(RELATIVE_PATH TELEOP_PC_UP /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${PROJECT_SOURCE_DIR}/deploy/package/teleop-driver.pc.in ${CMAKE_BINARY_DIR}/package/teleop-driver.pc
               @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/package/teleop-driver.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT sdk)

# cpack -G DEB: one package of everything above.
set(CPACK_PACKAGE_NAME teleop)
set(CPACK_PACKAGE_VENDOR "teleop project")
set(CPACK_PACKAGE_CONTACT "teleop maintainers <teleop@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Cartesian space teleoperation of a dissimilar slave arm over DDS")
set(CPACK_PACKAGE_DESCRIPTION
    "A master arm (Barrett WAM) drives a kinematically dissimilar slave arm
(Titan II) in Cartesian space over Fast DDS: the master, mapper and slave
station processes, the operator console, a robot simulator behind a UDP
wire, and the driver plugin SDK for putting a real arm behind the slave.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/teleop")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
