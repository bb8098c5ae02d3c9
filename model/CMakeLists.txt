# fieldlens_model: world state, geometry and the paper's decision model. Pure C++ and
# Eigen (nlohmann-json only to parse formation text handed in): no GL, no sockets, no files.
add_library(fieldlens_model STATIC
  play_mode.cpp
  field_geometry.cpp
  world_state.cpp
  kick_ability.cpp
  visual_angle.cpp
  evaluation.cpp
  interference.cpp
  iso_angle_arc.cpp
  shot_evaluation.cpp
  possession.cpp
  formation.cpp
  offense.cpp
  defense.cpp
  world_decisions.cpp
  decision_text.cpp
  what_if.cpp
  ball_course.cpp
  shooting_grid.cpp
  contour_lines.cpp
  offside_line.cpp
  shots.cpp
  calibration.cpp
  xg_model.cpp
  measure.cpp
  reach_time.cpp
  pitch_control.cpp
  control_grid.cpp
  xg_field.cpp
)
target_include_directories(fieldlens_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_model PUBLIC Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json fieldlens_warnings)
# GCC 12 with -march=native warns falsely (-Wmaybe-uninitialized) inside Eigen's AVX-512
# GEMM/GEMV kernels, which the logistic fits of calibration.cpp instantiate.
set_source_files_properties(calibration.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The grid's inner loop calls sqrt and divides per cell: without errno to set or traps to keep
# in order, the compiler vectorises it (one cell a lane).
set_source_files_properties(control_grid.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
