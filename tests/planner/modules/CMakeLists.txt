# Test modules for the PDDL/M benchmarks (../shared/benchmarks/tfd-modular) and for the module
# failure tests. Built like third-party TFD/M modules: shared libraries that see only the public
# module API, through its TFD/M include path. All land in one folder so tests and users can point
# --module-path (or ATTACHE_MODULE_PATH) at it:
#   attache-cli validate DOMAIN PROBLEM PLAN --module-path <build>/tests/planner/modules
set(ATTACHE_TEST_MODULE_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL
    "Folder holding libtestModule.so, libtransportModule.so, libcrewPlanningModule.so")

# attache_test_module(TARGET OUTPUT_NAME SOURCE): lib<OUTPUT_NAME>.so in ATTACHE_TEST_MODULE_DIR.
function(attache_test_module target output source)
  add_library(${target} SHARED ${source})
  target_include_directories(${target} PRIVATE "${ATTACHE_SOURCE_ROOT}/planner/symbolic/module_api")
  target_compile_options(${target} PRIVATE -Wall -Wno-unused-parameter)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output}
    PREFIX "lib"
    SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY "${ATTACHE_TEST_MODULE_DIR}")
endfunction()

attache_test_module(tfdm_test_module testModule test_module.cpp)
attache_test_module(tfdm_transport_module transportModule transport_module.cpp)
attache_test_module(tfdm_crew_planning_module crewPlanningModule crew_planning_module.cpp)
attache_test_module(attache_faulty_module faultyModule faulty_module.cpp)
# Memoization tests of the search (tests/planner/symbolic/test_module_cache.cpp).
attache_test_module(attache_search_test_module searchTestModule search_test_module.cpp)

add_custom_target(attache_test_modules DEPENDS tfdm_test_module tfdm_transport_module
                  tfdm_crew_planning_module attache_faulty_module
                  attache_search_test_module)
