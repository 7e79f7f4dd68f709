# The time vocabulary (header only): seconds <-> std::chrono durations, nanosecond time stamps.
add_library(teleop_time INTERFACE)
add_library(teleop::time ALIAS teleop_time)
target_include_directories(teleop_time INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_time PROPERTIES EXPORT_NAME time)
