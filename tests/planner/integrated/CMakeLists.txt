# Integrated planning: the manipulation module library through its entry points, problem sets,
# the integrated planner end-to-end on a few fast instances.
attache_test(test_manipulation_module SOURCES test_manipulation_module.cpp
             DEPS attache_manipulation_domain attache_core nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
             LABELS integrated TIMEOUT 300)
target_include_directories(test_manipulation_module PRIVATE
                           "${ATTACHE_SOURCE_ROOT}/planner/symbolic/module_api")
target_compile_definitions(test_manipulation_module PRIVATE
  ATTACHE_MANIPULATION_MODULE_DIR="${ATTACHE_MANIPULATION_MODULE_DIR}")
add_dependencies(test_manipulation_module attache_manipulation)

attache_test(test_integrated_planner SOURCES test_integrated_planner.cpp
             DEPS attache_integrated nlohmann_json::nlohmann_json LABELS integrated TIMEOUT 600)
add_dependencies(test_integrated_planner attache_manipulation)

attache_test(test_dexterity_problems SOURCES test_dexterity_problems.cpp
             DEPS attache_integrated LABELS integrated TIMEOUT 600)
add_dependencies(test_dexterity_problems attache_manipulation)

# The failure memo alone (no scene, no motion query): compiled from its source, since the module
# library exports only the TFD/M entry points.
attache_test(test_failure_memo
             SOURCES test_failure_memo.cpp ${ATTACHE_SOURCE_ROOT}/planner/modules/failure_memo.cpp
             DEPS attache_manipulation_domain attache_motion LABELS integrated TIMEOUT 60)
