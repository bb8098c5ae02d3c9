# fieldlens_model: world state, geometry and the paper's decision model. Pure C++ and
# Eigen: no GL, no sockets, no files.
add_library(fieldlens_model STATIC
  play_mode.cpp
  field_geometry.cpp
  world_state.cpp
)
target_include_directories(fieldlens_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_model PUBLIC Eigen3::Eigen PRIVATE fieldlens_warnings)
