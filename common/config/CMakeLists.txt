# Config loading: YAML files into plain validated structs. Errors name file, line, key and value.
file(GLOB config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_config ${config_sources})
add_library(teleop::config ALIAS teleop_config)
target_include_directories(teleop_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_config PROPERTIES EXPORT_NAME config)
target_link_libraries(teleop_config PUBLIC teleop::time teleop::kinematics teleop::ik teleop::mapping teleop::bilateral teleop::driver
                                           teleop::master_params teleop::slave_params teleop::mapper_params
                                           teleop::transport_params PRIVATE yaml-cpp)
