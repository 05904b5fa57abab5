# Robustness (issue 8): determinism and resource bounds across modules, and regression tests for
# what the sanitizers found. Bad-input rows live in tests/app/test_bad_input.cpp, fuzz
# regressions in tests/fuzz.
attache_test(test_robustness_search_bounds SOURCES test_search_bounds.cpp DEPS attache_symbolic
  LABELS robustness TIMEOUT 300)
attache_test(test_robustness_open_list SOURCES test_open_list.cpp DEPS attache_symbolic
  LABELS robustness)
attache_test(test_robustness_ply_check SOURCES test_ply_check.cpp DEPS attache_core
  LABELS robustness)
attache_test(test_robustness_collada_check SOURCES test_collada_check.cpp DEPS attache_core
  LABELS robustness)
attache_test(test_robustness_output_file SOURCES test_output_file.cpp DEPS attache_core
  LABELS robustness)
# render --out: PNGs written atomically (ui::write_png through write_file_atomically).
attache_test(test_robustness_render_output SOURCES test_render_output.cpp
  DEPS attache_cli_lib attache_ui LABELS robustness TIMEOUT 300)
# End to end through attache-cli: --memory-limit, --reproducible, batch --jobs, the integrated
# planner's time limit and cancellation.
attache_test(test_robustness_cli_bounds SOURCES test_cli_bounds.cpp
  DEPS attache_cli_lib attache_integrated nlohmann_json::nlohmann_json LABELS robustness TIMEOUT 900)
if(TARGET attache-cli)
  add_dependencies(test_robustness_cli_bounds attache-cli)
  target_compile_definitions(test_robustness_cli_bounds PRIVATE
    ATTACHE_CLI_EXECUTABLE="$<TARGET_FILE:attache-cli>")
endif()
if(TARGET attache_manipulation)
  add_dependencies(test_robustness_cli_bounds attache_manipulation)
endif()
