# Tests of app/: the CLI driven through attache::cli::run.

# One executable per subcommand test file (test_<name>.cpp); add yours to the list.
foreach(name scene_info_command default_command bad_input validate_command plan_command)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_app_${name} SOURCES test_${name}.cpp cli_runner.h
                 DEPS attache_cli_lib nlohmann_json::nlohmann_json LABELS app)
    target_compile_definitions(test_app_${name} PRIVATE
      ATTACHE_TEST_DATA_DIR="${ATTACHE_SOURCE_ROOT}/tests/data")
  endif()
endforeach()
