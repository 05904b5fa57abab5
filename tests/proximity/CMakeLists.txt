# Proximity tests: brute-force referees on small meshes (seconds); FCL only as a reference.
foreach(name triangle_distance gjk spatial_hash mesh_distance distance_engine scene_distance)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_proximity_${name} SOURCES test_${name}.cpp DEPS attache_proximity LABELS proximity)
  endif()
endforeach()
