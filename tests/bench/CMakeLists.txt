# Benchmarks (timing executables and drivers; results in docs/benchmarks.md).
# SHARED FILE: each area adds its own targets; keep edits small and additive.

# Symbolic planner: one planner run as a JSON line, for tests/bench/symbolic_ipc.py.
add_executable(symbolic-plan-bench symbolic_plan_bench.cpp)
target_include_directories(symbolic-plan-bench PRIVATE "${ATTACHE_SOURCE_ROOT}")
target_link_libraries(symbolic-plan-bench PRIVATE attache_symbolic nlohmann_json::nlohmann_json)

# Motion (issue 4): ours vs OMPL PRM / RRTConnect with FCL discrete checking on the paper scenes.
if(TARGET attache_motion_testing)
  add_executable(bench_motion bench_motion.cpp)
  target_include_directories(bench_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(bench_motion PRIVATE attache_motion attache_motion_testing
                                             ${ATTACHE_OMPL_LIBRARY})
endif()

# Proximity (issue 3): ours vs FCL on the paper scenes (exact, bounded, lower bound, collision)
# and growth with mesh size.
add_executable(bench_proximity bench_proximity.cpp)
target_link_libraries(bench_proximity PRIVATE attache_proximity)

# Scenes (issue 6): which grasps pick each movable and where it can be put down, with one
# roadmap for the whole survey (used to lay out scenes/tables.yaml; docs/scenes.md).
add_executable(scene_reach_survey scene_reach_survey.cpp)
target_link_libraries(scene_reach_survey PRIVATE attache_motion)

# Integrated planning (issue 6): the dense FCL validation of planned tables/dexterity plans,
# timed alone on fixed trajectories (docs/benchmarks.md, "Integrated planning").
add_executable(integrated_validation_bench integrated_validation_bench.cpp)
target_link_libraries(integrated_validation_bench PRIVATE attache_integrated)
