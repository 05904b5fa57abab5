# proximity: our distance engine (paper §IV) and an FCL reference backend behind one interface.
# FCL is a private dependency: its headers appear only in fcl_distance_engine.cpp.
attache_library(attache_proximity
  SOURCES triangle_distance.cpp
          exact_predicates.cpp
          convex_hull.cpp
          gjk.cpp
          spatial_hash.cpp
          distance_mesh.cpp
          mesh_distance.cpp
          distance_engine.cpp
          scene_pair_engine.cpp
          our_distance_engine.cpp
          fcl_distance_engine.cpp
  PUBLIC_DEPS attache_core
  PRIVATE_DEPS fcl)
