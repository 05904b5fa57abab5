# planner/motion: certified PRM (paper §III) on OMPL. OMPL stays private: its headers appear only
# in .cpp files, so users of attache_motion never see them.
attache_library(attache_motion
  SOURCES cartesian_path.cpp
          dynamic_factor.cpp
          edge_certifier.cpp
          factor_cache.cpp
          motion_bounds.cpp
          motion_planner.cpp
          path_checker.cpp
          path_shortcutter.cpp
          roadmap.cpp
          roadmap_connector.cpp
          roadmap_search.cpp
          scene_bodies.cpp
          trajectory.cpp
  PUBLIC_DEPS attache_core Threads::Threads
  PRIVATE_DEPS ${OMPL_LIBRARIES})
target_include_directories(attache_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
