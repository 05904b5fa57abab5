# Proximity tests: brute-force referees on small meshes (seconds); FCL only as a reference.
foreach(name triangle_distance convex_hull gjk spatial_hash mesh_distance distance_engine scene_distance)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_proximity_${name} SOURCES test_${name}.cpp DEPS attache_proximity LABELS proximity)
  endif()
endforeach()
# `attache-cli distance` (lives here rather than tests/app: it is the proximity engine's CLI).
attache_test(test_proximity_distance_command SOURCES test_distance_command.cpp
  DEPS attache_cli_lib attache_proximity nlohmann_json::nlohmann_json LABELS "proximity;app")
