# Message types (teleop::msg) generated from the IDL files at build time by fastddsgen.
# Nothing generated is kept in the source tree: the code lives in the build directory.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(TELEOP_FASTDDSGEN fastddsgen REQUIRED)

set(idl_names Geometry JointState CartesianCommand OperatorCommand StationStatus Wrench)
set(idl_generated_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(idl_generated_dir ${idl_generated_root}/teleop/msg)

set(idl_files)
set(idl_outputs)
foreach(name ${idl_names})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND idl_outputs
    ${idl_generated_dir}/${name}.h ${idl_generated_dir}/${name}.cxx
    ${idl_generated_dir}/${name}PubSubTypes.h ${idl_generated_dir}/${name}PubSubTypes.cxx)
endforeach()

# One fastddsgen run for all files: an IDL that #includes another regenerates the included
# file's code too, so separate runs would race on it in a parallel build. fastddsgen exits 255
# when the output directory does not exist, hence make_directory first.
add_custom_command(
  OUTPUT ${idl_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${idl_generated_dir}
  COMMAND ${TELEOP_FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${idl_generated_dir}
          ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: generating teleop::msg types"
  VERBATIM)

set(idl_sources ${idl_outputs})
list(FILTER idl_sources INCLUDE REGEX "\\.cxx$")
add_library(teleop_idl ${idl_sources})
add_library(teleop::idl ALIAS teleop_idl)
# Consumers include "teleop/msg/JointStatePubSubTypes.h"; SYSTEM keeps the generated headers
# out of the project's warning set.
target_include_directories(teleop_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${idl_generated_root}> $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_idl PROPERTIES EXPORT_NAME idl)
target_include_directories(teleop_idl PRIVATE ${idl_generated_dir})
target_link_libraries(teleop_idl PUBLIC fastcdr fastrtps)
# Generated code is not ours to fix.
target_compile_options(teleop_idl PRIVATE -w)
set_target_properties(teleop_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The ROS 2 standard messages of the ROS 2 mirror (ros2/Ros2StandardMessages.idl: modules
# pkg::msg::dds_, types ending in '_', as ROS 2 names them on the wire). Not part of the SDK:
# only the mirror writes them.
set(ros2_idl ${CMAKE_CURRENT_SOURCE_DIR}/ros2/Ros2StandardMessages.idl)
set(ros2_generated_dir ${idl_generated_root}/ros2_msgs)
set(ros2_outputs ${ros2_generated_dir}/Ros2StandardMessages.h ${ros2_generated_dir}/Ros2StandardMessages.cxx
                 ${ros2_generated_dir}/Ros2StandardMessagesPubSubTypes.h
                 ${ros2_generated_dir}/Ros2StandardMessagesPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${ros2_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ros2_generated_dir}
  COMMAND ${TELEOP_FASTDDSGEN} -replace -d ${ros2_generated_dir} ${ros2_idl}
  DEPENDS ${ros2_idl}
  COMMENT "fastddsgen: generating the ROS 2 standard message types"
  VERBATIM)
add_library(teleop_ros2_idl STATIC ${ros2_generated_dir}/Ros2StandardMessages.cxx
                                   ${ros2_generated_dir}/Ros2StandardMessagesPubSubTypes.cxx)
target_include_directories(teleop_ros2_idl SYSTEM PUBLIC ${idl_generated_root})
target_include_directories(teleop_ros2_idl PRIVATE ${ros2_generated_dir})
target_link_libraries(teleop_ros2_idl PUBLIC fastcdr fastrtps)
target_compile_options(teleop_ros2_idl PRIVATE -w)
