# fieldlens_scene: what-if scene files (JSON) and the embedded formations by name.
# Added from the top-level CMakeLists after app/ (it needs fieldlens_embedded) and linked
# into the fieldlens executable here; GUI / render code links it where it loads scenes.
add_library(fieldlens_scene STATIC
  scene_file.cpp
  scene_from_log.cpp
  scene_view.cpp
)
target_include_directories(fieldlens_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_scene PUBLIC fieldlens_model fieldlens_monitor fieldlens_embedded fieldlens_view fieldlens_text
                      nlohmann_json::nlohmann_json
                      PRIVATE fieldlens_warnings)
target_link_libraries(fieldlens PRIVATE fieldlens_scene)
target_link_libraries(fieldlens_gui PUBLIC fieldlens_scene)  # File > Open / Save scene, New sandbox
