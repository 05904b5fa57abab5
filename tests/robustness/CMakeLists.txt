# Robustness (issue 8): determinism and resource bounds across modules, and regression tests for
# what the sanitizers found. Bad-input rows live in tests/app/test_bad_input.cpp, fuzz
# regressions in tests/fuzz.
attache_test(test_robustness_search_bounds SOURCES test_search_bounds.cpp DEPS attache_symbolic
  LABELS robustness TIMEOUT 300)
attache_test(test_robustness_open_list SOURCES test_open_list.cpp DEPS attache_symbolic
  LABELS robustness)
attache_test(test_robustness_ply_check SOURCES test_ply_check.cpp DEPS attache_core
  LABELS robustness)
attache_test(test_robustness_output_file SOURCES test_output_file.cpp DEPS attache_core
  LABELS robustness)
