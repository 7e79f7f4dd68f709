# The words of enums (header only): one table of value and word per enum, read both ways.
add_library(teleop_words INTERFACE)
add_library(teleop::words ALIAS teleop_words)
target_include_directories(teleop_words INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>)
set_target_properties(teleop_words PROPERTIES EXPORT_NAME words)
