# The CLI's logic is a library so tests reach every subcommand; executables only forward argv.
attache_library(attache_cli_lib
  SOURCES cli.cpp
          commands/scene_info_command.cpp
          commands/problem_command.cpp
          commands/render_command.cpp
          commands/move_command.cpp
          commands/distance_command.cpp
          commands/validate_command.cpp
          commands/plan_command.cpp
          commands/plan_scene_mode.cpp
          commands/batch_command.cpp
          commands/default_command.cpp
          commands/option_checks.cpp
          commands/memory_limit.cpp
          commands/json_measurements.cpp
  PUBLIC_DEPS attache_core
  PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json attache_ui)
# Integrated planning (planner/integrated): problem, plan --scene, batch.
target_link_libraries(attache_cli_lib PRIVATE attache_integrated)
# move: the certified motion planner (planner/motion).
target_link_libraries(attache_cli_lib PRIVATE attache_motion)
# validate: the symbolic planner's plan reader and validator.
target_link_libraries(attache_cli_lib PRIVATE attache_symbolic)
# distance: the proximity engines (ours and FCL).
target_link_libraries(attache_cli_lib PRIVATE attache_proximity)

add_executable(attache-cli attache_cli_main.cpp)
target_link_libraries(attache-cli PRIVATE attache_cli_lib)

if(ATTACHE_BUILD_GUI AND TARGET attache_ui_qt)
  add_executable(attache attache_gui_main.cpp)
  target_link_libraries(attache PRIVATE attache_ui_qt)
endif()
