# Tests of model/: the paper's functions, the grid against its scalar oracle, formations,
# possession and every decision branch; and the `fieldlens eval` command end to end.
add_executable(model_tests
  evaluation_test.cpp
  interference_test.cpp
  formation_test.cpp
  decisions_test.cpp
  ball_course_test.cpp
  contour_lines_test.cpp
  offside_line_test.cpp
  calibration_test.cpp
  measure_test.cpp
  pitch_control_test.cpp
  control_grid_test.cpp
)
target_link_libraries(model_tests PRIVATE fieldlens_model GTest::gtest_main nlohmann_json::nlohmann_json fieldlens_warnings)
target_compile_definitions(model_tests PRIVATE FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(model_tests DISCOVERY_MODE PRE_TEST)

# `fieldlens eval` run as a process: exit codes and the JSON keys.
add_executable(eval_command_tests eval_command_test.cpp)
target_link_libraries(eval_command_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                      fieldlens_warnings)
target_include_directories(eval_command_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(eval_command_tests PRIVATE FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>")
add_dependencies(eval_command_tests fieldlens)
gtest_discover_tests(eval_command_tests DISCOVERY_MODE PRE_TEST)

# The model on a real game log (read through monitor/); skips when the fixture is absent.
add_executable(model_real_game_tests real_game_test.cpp)
target_link_libraries(model_real_game_tests PRIVATE fieldlens_model fieldlens_monitor
                      GTest::gtest_main fieldlens_warnings)
target_compile_definitions(model_real_game_tests PRIVATE
  FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(model_real_game_tests DISCOVERY_MODE PRE_TEST)

# The what-if layer, its undo history and the kick-off sandbox.
add_executable(model_what_if_tests what_if_test.cpp)
target_link_libraries(model_what_if_tests PRIVATE fieldlens_model GTest::gtest_main fieldlens_warnings)
target_compile_definitions(model_what_if_tests PRIVATE FIELDLENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(model_what_if_tests DISCOVERY_MODE PRE_TEST)

# Shots from the real corpus games (model/shots.h read through monitor/); skips without them.
add_executable(model_shots_tests shots_test.cpp)
target_link_libraries(model_shots_tests PRIVATE fieldlens_model fieldlens_monitor GTest::gtest_main fieldlens_warnings)
target_compile_definitions(model_shots_tests PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(model_shots_tests DISCOVERY_MODE PRE_TEST)
