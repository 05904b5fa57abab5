# planner/modules: the manipulation module library (the paper's libTraj.so) and the scene ↔ PDDL
# encoding it shares with the problem generator.

# Scene → PDDL objects and fluents, and the places' initial occupancy. Static so the generator
# and the module library agree on them.
attache_library(attache_manipulation_domain
  SOURCES domain_encoding.cpp
          data_paths.cpp
          place_occupancy.cpp
  PUBLIC_DEPS attache_core)

# The module library the domain names (checkTransit@libattache_manipulation.so, ...). It sees the
# symbolic planner only through the public module API header; everything it links statically
# stays hidden (--exclude-libs) so it cannot clash with a host that links the same code.
attache_library(attache_manipulation SHARED
  SOURCES module_options.cpp
          geometric_snapshot.cpp
          manipulation_session.cpp
          geometric_knowledge.cpp
          failure_memo.cpp
          path_recertifier.cpp
          manipulation_module.cpp
  PRIVATE_DEPS attache_manipulation_domain attache_motion attache_core
               nlohmann_json::nlohmann_json)
target_include_directories(attache_manipulation PRIVATE
                           "${ATTACHE_SOURCE_ROOT}/planner/symbolic/module_api")
target_link_options(attache_manipulation PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:-Bsymbolic")
set_target_properties(attache_manipulation PROPERTIES
  OUTPUT_NAME attache_manipulation
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/modules")
set(ATTACHE_MANIPULATION_MODULE_DIR "${CMAKE_BINARY_DIR}/modules" CACHE INTERNAL
    "Folder holding libattache_manipulation.so")
