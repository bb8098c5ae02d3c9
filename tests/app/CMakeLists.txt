# Tests of app/: view logic without pixels, and headless (EGL surfaceless) frames.
add_executable(app_view_tests field_transform_test.cpp playback_test.cpp timeline_marks_test.cpp)
target_link_libraries(app_view_tests PRIVATE fieldlens_view GTest::gtest_main fieldlens_warnings)
gtest_discover_tests(app_view_tests DISCOVERY_MODE PRE_TEST)

add_executable(app_render_tests headless_ui_test.cpp heatmap_gpu_test.cpp screenshot_test.cpp
               timeline_source_test.cpp)
target_link_libraries(app_render_tests PRIVATE fieldlens_render GTest::gtest_main fieldlens_warnings)
target_compile_definitions(app_render_tests PRIVATE
  FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
  FIELDLENS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_render_tests DISCOVERY_MODE PRE_TEST)

add_executable(app_gui_tests settings_test.cpp game_session_test.cpp)
target_compile_definitions(app_gui_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
target_link_libraries(app_gui_tests PRIVATE fieldlens_gui GTest::gtest_main fieldlens_warnings)
gtest_discover_tests(app_gui_tests DISCOVERY_MODE PRE_TEST)

# The CLI as a user runs it (spawns the fieldlens binary).
add_executable(app_cli_tests render_command_test.cpp)
target_link_libraries(app_cli_tests PRIVATE fieldlens_render GTest::gtest_main fieldlens_warnings)
add_dependencies(app_cli_tests fieldlens)
target_compile_definitions(app_cli_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
                           FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_cli_tests DISCOVERY_MODE PRE_TEST)
