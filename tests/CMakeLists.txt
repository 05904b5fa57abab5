# Tests mirror the modules. Each folder registers its own GoogleTest executables.
foreach(dir core proximity planner ui app bench fuzz robustness)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
