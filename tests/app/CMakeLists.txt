# Tests of app/: view logic without pixels, and headless (EGL surfaceless) frames.
add_executable(app_view_tests field_transform_test.cpp playback_test.cpp timeline_marks_test.cpp shortcuts_test.cpp
               file_browser_test.cpp tools_test.cpp menu_hints_test.cpp save_dialog_test.cpp agent_mind_test.cpp)
target_link_libraries(app_view_tests PRIVATE fieldlens_view GTest::gtest_main fieldlens_warnings)
target_compile_definitions(app_view_tests PRIVATE FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(app_view_tests DISCOVERY_MODE PRE_TEST)

# The decision strip's series (off the UI thread) against decide_all, and its columns.
add_executable(app_decision_series_tests decision_series_test.cpp decision_strip_owner_test.cpp)
target_link_libraries(app_decision_series_tests PRIVATE fieldlens_view fieldlens_scene GTest::gtest_main
                      fieldlens_warnings)
target_compile_definitions(app_decision_series_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(app_decision_series_tests DISCOVERY_MODE PRE_TEST)

add_executable(app_render_tests headless_ui_test.cpp heatmap_gpu_test.cpp screenshot_test.cpp static_field_cache_test.cpp
               timeline_source_test.cpp overlay_geometry_test.cpp overlay_panel_test.cpp partial_redraw_test.cpp
               player_marks_test.cpp heatmap_contour_paths_test.cpp frame_view_changed_test.cpp analysis_panel_test.cpp
               pitch_control_gpu_test.cpp agent_layers_test.cpp golden_check.cpp)
target_link_libraries(app_render_tests PRIVATE fieldlens_frame fieldlens_gui GTest::gtest_main fieldlens_warnings)
target_compile_definitions(app_render_tests PRIVATE
  FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
  FIELDLENS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_render_tests DISCOVERY_MODE PRE_TEST)

add_executable(app_gui_tests settings_test.cpp game_session_test.cpp scene_requests_test.cpp huge_pages_test.cpp
               window_input_test.cpp driver_preload_test.cpp
               compose_cache_test.cpp shared_buffer_prefault_test.cpp present_plan_test.cpp launch_tuning_test.cpp
               request_dispatch_test.cpp game_session_debug_test.cpp agent_session_test.cpp)
target_compile_definitions(app_gui_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
                           FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(app_gui_tests PRIVATE fieldlens_gui fieldlens_loopback_server GTest::gtest_main fieldlens_warnings)
gtest_discover_tests(app_gui_tests DISCOVERY_MODE PRE_TEST)

# The CLI as a user runs it (spawns the fieldlens binary).
add_executable(app_cli_tests render_command_test.cpp gui_options_test.cpp)
target_link_libraries(app_cli_tests PRIVATE fieldlens_frame GTest::gtest_main fieldlens_warnings)
add_dependencies(app_cli_tests fieldlens)
target_include_directories(app_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(app_cli_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
                           FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
                           FIELDLENS_VERSION="${PROJECT_VERSION}"
                           FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           FIELDLENS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(app_cli_tests DISCOVERY_MODE PRE_TEST)

# What-if scene files (fieldlens_scene): round trips, errors by JSON path, corrupt text.
add_executable(app_scene_tests test_scene.cpp)
target_link_libraries(app_scene_tests PRIVATE fieldlens_scene fieldlens_monitor GTest::gtest_main
                      fieldlens_warnings)
target_compile_definitions(app_scene_tests PRIVATE FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}" FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_scene_tests DISCOVERY_MODE PRE_TEST)

# `fieldlens decide` as a process (scenes' expectations, exit codes, a real log) and its JSON
# in-process over the whole game1 fixture.
add_executable(app_decide_tests test_decide.cpp)
target_link_libraries(app_decide_tests PRIVATE fieldlens_monitor nlohmann_json::nlohmann_json
                      GTest::gtest_main fieldlens_warnings)
add_dependencies(app_decide_tests fieldlens)
target_compile_definitions(app_decide_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
  FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
  FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_decide_tests DISCOVERY_MODE PRE_TEST)

add_executable(app_decide_fixture_tests test_decide_fixture.cpp ${PROJECT_SOURCE_DIR}/app/cli/decision_json.cpp)
target_include_directories(app_decide_fixture_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(app_decide_fixture_tests PRIVATE fieldlens_scene fieldlens_monitor
                      GTest::gtest_main fieldlens_warnings)
target_compile_definitions(app_decide_fixture_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(app_decide_fixture_tests DISCOVERY_MODE PRE_TEST)

# What-if in the GUI: drags / wheel / Esc / undo over the timeline, headless; inspector numbers.
add_executable(app_what_if_tests test_what_if.cpp)
target_link_libraries(app_what_if_tests PRIVATE fieldlens_frame fieldlens_scene GTest::gtest_main fieldlens_warnings)
gtest_discover_tests(app_what_if_tests DISCOVERY_MODE PRE_TEST)
add_executable(app_what_if_cli_tests test_what_if_render.cpp)
target_link_libraries(app_what_if_cli_tests PRIVATE fieldlens_frame fieldlens_scene GTest::gtest_main fieldlens_warnings)
add_dependencies(app_what_if_cli_tests fieldlens)
target_compile_definitions(app_what_if_cli_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
                           FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_what_if_cli_tests DISCOVERY_MODE PRE_TEST)

# Server > Apply what-if: the commands, and the datagrams that reach the loopback server.
add_executable(app_server_apply_tests server_apply_test.cpp)
target_include_directories(app_server_apply_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/monitor)
target_link_libraries(app_server_apply_tests PRIVATE fieldlens_gui fieldlens_loopback_server GTest::gtest_main
                      fieldlens_warnings)
gtest_discover_tests(app_server_apply_tests DISCOVERY_MODE PRE_TEST)

# The real window under its own Xvfb, driven by XTest (a click on a player, Space).
pkg_check_modules(XTST IMPORTED_TARGET xtst)
if(XTST_FOUND)
  add_executable(app_window_x_tests window_x_input_test.cpp)
  target_link_libraries(app_window_x_tests PRIVATE fieldlens_frame PkgConfig::XTST X11::X11 GTest::gtest_main
                        fieldlens_warnings)
  add_dependencies(app_window_x_tests fieldlens)
  target_compile_definitions(app_window_x_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
                             FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(app_window_x_tests DISCOVERY_MODE PRE_TEST)

  # The window resized, full screen and exposed, against the full redraw's picture in a second
  # Xvfb; and X errors reported and survived.
  add_executable(app_window_resize_tests window_resize_test.cpp x_error_handler_test.cpp window_options_test.cpp)
  target_link_libraries(app_window_resize_tests PRIVATE fieldlens_gui PkgConfig::XTST X11::X11 GTest::gtest_main
                        fieldlens_warnings)
  add_dependencies(app_window_resize_tests fieldlens)
  target_compile_definitions(app_window_resize_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>"
                             FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(app_window_resize_tests DISCOVERY_MODE PRE_TEST)
else()
  message(STATUS "xtst not found (Debian: libxtst-dev): the window's X input and resize tests are not built")
endif()

# Every command's output on hostile log strings (invalid UTF-8, NUL, controls, 10 kB), and
# the commands fuzzed end to end on damaged copies of real logs: in-process (fieldlens_cli).
add_executable(app_cli_safe_output_tests cli_safe_output_test.cpp command_fuzz_test.cpp)
target_link_libraries(app_cli_safe_output_tests PRIVATE fieldlens_cli GTest::gtest_main fieldlens_warnings)
target_include_directories(app_cli_safe_output_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(app_cli_safe_output_tests fieldlens)
target_compile_definitions(app_cli_safe_output_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
                           FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>" FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_cli_safe_output_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# `fieldlens analyse` in-process over the corpus: JSON, CSV and shards agree; the Analysis
# panel's holder finds what it finds.
add_executable(app_analyse_tests analyse_command_test.cpp shot_analysis_test.cpp)
target_link_libraries(app_analyse_tests PRIVATE fieldlens_cli GTest::gtest_main fieldlens_warnings)
target_include_directories(app_analyse_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(app_analyse_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
                           FIELDLENS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(app_analyse_tests DISCOVERY_MODE PRE_TEST)

# `fieldlens agentlog` in-process (fieldlens_cli) on the real game5_debug game.
add_executable(app_agentlog_command_tests agentlog_command_test.cpp)
target_link_libraries(app_agentlog_command_tests PRIVATE fieldlens_cli GTest::gtest_main ZLIB::ZLIB fieldlens_warnings)
target_include_directories(app_agentlog_command_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(app_agentlog_command_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(app_agentlog_command_tests DISCOVERY_MODE PRE_TEST)
