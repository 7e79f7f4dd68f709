# The driver plugin interface: the C ABI a driver plugin implements (driver_api.h, C only) and
# the station's loader and lifecycle around it (no Eigen, config or DDS).
include(GNUInstallDirs)
add_library(teleop_driver src/driver_plugin.cpp)
add_library(teleop::driver ALIAS teleop_driver)
target_include_directories(teleop_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_driver PUBLIC ${CMAKE_DL_LIBS})
target_compile_definitions(teleop_driver
                           PRIVATE TELEOP_INSTALLED_DRIVER_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/teleop/drivers")

# The SDK a plugin is written against: the C header only.
add_library(teleop_driver_sdk INTERFACE)
add_library(teleop::driver_sdk ALIAS teleop_driver_sdk)
target_include_directories(teleop_driver_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
