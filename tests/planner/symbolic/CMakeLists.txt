# Tests of planner/symbolic. SHARED FILE (front end/modules/validator and search developers):
# add your test names to the list below.
#
# Benchmark-driven tests read ../shared/benchmarks and GTEST_SKIP when it is absent; module tests
# load the libraries from tests/planner/modules.
foreach(name pddl_lexer pddl_parser pddl_benchmarks module_runtime plan_reader plan_validator tfd_modular
                grounder ff_heuristic search module_cache ipc_search grounding_limits
                pair_reachability plateau_restart lookahead)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_symbolic_${name} SOURCES test_${name}.cpp DEPS attache_symbolic
                 LABELS planner symbolic TIMEOUT 120)
    target_compile_definitions(test_symbolic_${name} PRIVATE
      ATTACHE_TEST_MODULE_DIR="${ATTACHE_TEST_MODULE_DIR}"
      ATTACHE_BENCHMARK_DIR="${ATTACHE_SOURCE_ROOT}/../shared/benchmarks"
      ATTACHE_TEST_DATA_DIR="${ATTACHE_SOURCE_ROOT}/tests/data")
    add_dependencies(test_symbolic_${name} attache_test_modules)
  endif()
endforeach()
