# planner/motion: certified PRM (paper §III) on OMPL. OMPL stays private: its headers appear only
# in .cpp files, so users of attache_motion never see them.
# omplConfig.cmake lists boost's unversioned .so dev links and "ode" in OMPL_LIBRARIES, which a
# runtime-only boost install lacks; libompl.so records its own dependencies, so link it alone.
list(GET OMPL_LIBRARIES 0 ATTACHE_OMPL_LIBRARY)
set(ATTACHE_OMPL_LIBRARY "${ATTACHE_OMPL_LIBRARY}" CACHE INTERNAL "libompl without its link-time extras")
attache_library(attache_motion
  SOURCES cartesian_path.cpp
          dynamic_factor.cpp
          edge_certifier.cpp
          factor_cache.cpp
          motion_bounds.cpp
          motion_planner.cpp
          pair_hint.cpp
          path_checker.cpp
          path_shortcutter.cpp
          proximity_clearance_world.cpp
          recent_kinematics.cpp
          roadmap.cpp
          roadmap_connector.cpp
          roadmap_search.cpp
          scene_bodies.cpp
          trajectory.cpp
          tree_connector.cpp
  PUBLIC_DEPS attache_core Threads::Threads
  PRIVATE_DEPS attache_proximity ${ATTACHE_OMPL_LIBRARY})
target_include_directories(attache_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
