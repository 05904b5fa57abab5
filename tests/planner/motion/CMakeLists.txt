# Motion planner tests. The FCL reference world is a test-support library shared with the
# benchmark in tests/bench (FCL is never linked into the product's planner).
add_library(attache_motion_testing STATIC support/fcl_clearance_world.cpp
                                          support/static_certifier.cpp)
target_include_directories(attache_motion_testing PUBLIC "${ATTACHE_SOURCE_ROOT}")
target_link_libraries(attache_motion_testing PUBLIC attache_motion PRIVATE fcl)

foreach(name motion_bounds edge_certifier trajectory roadmap motion_planner tree_connector
             pair_hint plan_control path_shortcutter recent_kinematics path_checker)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_motion_${name} SOURCES test_${name}.cpp
                 DEPS attache_motion attache_motion_testing LABELS motion)
  endif()
endforeach()
# The edge referee compares with OMPL's DiscreteMotionValidator, so it sees OMPL directly.
if(TARGET test_motion_edge_certifier)
  target_include_directories(test_motion_edge_certifier SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(test_motion_edge_certifier PRIVATE ${ATTACHE_OMPL_LIBRARY})
endif()
