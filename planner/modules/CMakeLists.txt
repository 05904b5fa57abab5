# planner/modules: the manipulation module library (the paper's libTraj.so) and the scene ↔ PDDL
# encoding it shares with the problem generator.

# Scene → PDDL objects and fluents. Static so the generator and the module library agree on it.
attache_library(attache_manipulation_domain
  SOURCES domain_encoding.cpp
          data_paths.cpp
  PUBLIC_DEPS attache_core)
