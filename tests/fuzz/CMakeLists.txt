# Robustness: fuzz entry points (always built), the regression test that replays every input the
# fuzzers ever found (normal CI), and — with -DATTACHE_FUZZ=ON and clang — the libFuzzer targets.
attache_library(attache_fuzz_entry_points
  SOURCES fuzz_entry_points.cpp
  PUBLIC_DEPS attache_core attache_symbolic)

attache_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp DEPS attache_fuzz_entry_points
  LABELS robustness TIMEOUT 300)
target_compile_definitions(test_fuzz_regressions PRIVATE
  ATTACHE_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(ATTACHE_FUZZ)
  foreach(target pddl scene urdf mesh plan)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE attache_fuzz_entry_points)
    target_link_options(fuzz_${target} PRIVATE ${ATTACHE_FUZZ_LINK_FLAGS})
  endforeach()
endif()
