# Benchmarks (timing executables and drivers; results in docs/benchmarks.md).
# SHARED FILE: each area adds its own targets; keep edits small and additive.

# Symbolic planner: one planner run as a JSON line, for tests/bench/symbolic_ipc.py.
add_executable(symbolic-plan-bench symbolic_plan_bench.cpp)
target_include_directories(symbolic-plan-bench PRIVATE "${ATTACHE_SOURCE_ROOT}")
target_link_libraries(symbolic-plan-bench PRIVATE attache_symbolic nlohmann_json::nlohmann_json)
