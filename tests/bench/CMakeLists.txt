# Benchmarks (not part of ctest): small timing executables; figures go to docs/benchmarks.md.
# Each block is owned by one module; keep additions additive.
if(NOT ATTACHE_BUILD_BENCH)
  return()
endif()

# Proximity (issue 3): ours vs FCL on the paper scenes, and growth with mesh size.
add_executable(bench_proximity bench_proximity.cpp)
target_link_libraries(bench_proximity PRIVATE attache_proximity)
