# Libraries, one-way layers: kinematics <- ik <- mapping <- config <- transport <- stations.
add_subdirectory(kinematics)
foreach(layer ik mapping config transport)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
