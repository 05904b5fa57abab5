# ui tests: off-screen screenshot regression against golden PNGs (OSMesa, no display), the
# render command's argument handling, and the operator application under Xvfb.
set(ATTACHE_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/golden")
set(ATTACHE_SCREENSHOT_OUT "${CMAKE_CURRENT_BINARY_DIR}/screenshots")

attache_test(test_ui_screenshots SOURCES test_screenshots.cpp screenshot_fixtures.cpp
             DEPS attache_ui LABELS ui TIMEOUT 300)
target_compile_definitions(test_ui_screenshots PRIVATE
  ATTACHE_GOLDEN_DIR="${ATTACHE_GOLDEN_DIR}" ATTACHE_SCREENSHOT_OUT="${ATTACHE_SCREENSHOT_OUT}")

attache_test(test_ui_view_model SOURCES test_view_model.cpp screenshot_fixtures.cpp
             DEPS attache_ui LABELS ui)

attache_test(test_ui_render_command SOURCES test_render_command.cpp DEPS attache_cli_lib
             LABELS ui TIMEOUT 300)

# The GUI test needs Qt and an X server. CI runs ctest inside xvfb-run; without a display the
# test runs itself under xvfb-run when that exists, and is skipped (exit code 77) otherwise.
if(TARGET attache_ui_qt)
  find_package(Qt5 COMPONENTS Test QUIET)
endif()
find_program(ATTACHE_XVFB_RUN xvfb-run)
if(TARGET attache_ui_qt AND Qt5Test_FOUND)
  set(CMAKE_AUTOMOC ON)
  add_executable(test_ui_gui test_gui.cpp screenshot_fixtures.cpp)
  target_link_libraries(test_ui_gui PRIVATE attache_ui_qt Qt5::Test)
  target_include_directories(test_ui_gui PRIVATE "${ATTACHE_SOURCE_ROOT}")
  target_compile_definitions(test_ui_gui PRIVATE ATTACHE_SCREENSHOT_OUT="${ATTACHE_SCREENSHOT_OUT}")
  add_test(NAME ui_gui
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh" "${ATTACHE_XVFB_RUN}"
                   $<TARGET_FILE:test_ui_gui>
           WORKING_DIRECTORY "${ATTACHE_SOURCE_ROOT}")
  set_tests_properties(ui_gui PROPERTIES LABELS "ui;gui" TIMEOUT 300 SKIP_RETURN_CODE 77
                       ${ATTACHE_SANITIZER_TEST_PROPERTIES})
endif()
if(TARGET attache)
  add_test(NAME ui_gui_exit_codes
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh" "${ATTACHE_XVFB_RUN}"
                   "${CMAKE_CURRENT_SOURCE_DIR}/test_gui_exit_codes.sh" $<TARGET_FILE:attache>
                   "${ATTACHE_SOURCE_ROOT}/scenes/tables.yaml"
           WORKING_DIRECTORY "${ATTACHE_SOURCE_ROOT}")
  set_tests_properties(ui_gui_exit_codes PROPERTIES LABELS "ui;gui" TIMEOUT 300 SKIP_RETURN_CODE 77
                       ${ATTACHE_SANITIZER_TEST_PROPERTIES})
endif()
