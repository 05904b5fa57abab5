# planner/integrated: the paper's system as one library — problems from scenes and goals, the
# symbolic planner running the manipulation modules, plan validation and plan.json.
attache_library(attache_integrated
  SOURCES problem_generator.cpp
          geometric_validator.cpp
          integrated_planner.cpp
          plan_json.cpp
          batch_runner.cpp
          occupancy.cpp
          module_stopper.cpp
  PUBLIC_DEPS attache_manipulation_domain attache_symbolic attache_core
  PRIVATE_DEPS attache_proximity attache_motion nlohmann_json::nlohmann_json yaml-cpp
               ${CMAKE_DL_LIBS})
# The planner finds the module library it was built with (then --module-path, ATTACHE_MODULE_PATH).
target_compile_definitions(attache_integrated PRIVATE
  ATTACHE_MANIPULATION_MODULE_DIR="${ATTACHE_MANIPULATION_MODULE_DIR}")
add_dependencies(attache_integrated attache_manipulation)
