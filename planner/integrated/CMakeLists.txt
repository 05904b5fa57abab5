# planner/integrated: the paper's system as one library — problems from scenes and goals, the
# symbolic planner running the manipulation modules, plan validation and plan.json.
attache_library(attache_integrated
  SOURCES problem_generator.cpp
  PUBLIC_DEPS attache_manipulation_domain attache_symbolic attache_core)
