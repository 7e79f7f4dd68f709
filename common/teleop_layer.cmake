# teleop_layer(NAME SOURCES ... LINKS ...): one layer's library, teleop_<NAME> (alias
# teleop::<NAME>, exported as <NAME>), with the layer's include/ folder as its public headers and
# the layers it builds on linked. Included by each layer's CMakeLists.txt (so bench/ can build a
# layer on its own).
function(teleop_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;LINKS" ${ARGN})
  add_library(teleop_${name} ${LAYER_SOURCES})
  add_library(teleop::${name} ALIAS teleop_${name})
  target_include_directories(teleop_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
  set_target_properties(teleop_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(teleop_${name} PUBLIC ${LAYER_LINKS})
endfunction()
