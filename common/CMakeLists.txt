# Libraries, one-way layers: kinematics <- ik <- mapping <- config <- transport <- station (app support).
add_subdirectory(kinematics)
foreach(layer ik mapping config transport station)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
