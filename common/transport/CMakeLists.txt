# Transport: Fast DDS participant and QoS set-up, typed publishers and subscribers of the
# teleop::msg types. Depends on the generated message types (teleop::idl, built from idl/).
if(NOT TARGET teleop_idl)
  add_subdirectory(${PROJECT_SOURCE_DIR}/idl ${CMAKE_BINARY_DIR}/idl)
endif()

# The impairment's params (header only, below config: the deployment's transport.impairment
# section is read into them).
add_library(teleop_transport_params INTERFACE)
add_library(teleop::transport_params ALIAS teleop_transport_params)
target_include_directories(teleop_transport_params INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/params/include>
                                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(teleop_transport_params INTERFACE teleop::words)
set_target_properties(teleop_transport_params PROPERTIES EXPORT_NAME transport_params)

file(GLOB transport_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_transport ${transport_sources})
add_library(teleop::transport ALIAS teleop_transport)
target_include_directories(teleop_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OpenSSL and tinyxml2 (both already pulled in by Fast DDS) check the DDS Security files before
# the participant is created (credentials_check.cpp).
find_package(OpenSSL REQUIRED)
find_package(tinyxml2 REQUIRED)
target_link_libraries(teleop_transport PUBLIC teleop::transport_params teleop::idl fastrtps fastcdr PRIVATE OpenSSL::Crypto tinyxml2::tinyxml2)
