# Tests of planner/. SHARED FILE: the symbolic planner's developers (front end, search) and the
# motion planner's add their own subfolders/entries; keep edits small and additive.
add_subdirectory(modules)
foreach(dir symbolic motion integrated)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
