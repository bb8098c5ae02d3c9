# The fieldlens executable (GUI, headless renderer, CLI) and the app libraries under it:
#   fieldlens_embedded  shaders/, assets/sample/, assets/formations/, assets/xg/ compiled in
#   fieldlens_analysis  the shots of logs and their calibration (`analyse`, the Analysis panel)
#   fieldlens_view      view state, field<->screen transforms, playback, picking (no GL)
#   fieldlens_render    the field (layers, heatmap GPU pass, caches, partial redraw), EGL context;
#                       no ImGui window and nothing of app/ui
#   fieldlens_ui        the ImGui panels around the field (menus, timeline, inspector, help ...)
#   fieldlens_frame     the frame: the field and the panels, with the frame's input (shortcut
#                       keys, the mouse over the field) between them; the headless renderer
#   fieldlens_gui       the GLFW window and settings

# ---- embedded files: regenerated when a file is added, removed or changed ----
set(FIELDLENS_EMBED_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/embed/embed_files.cmake)
function(fieldlens_embed group)
  set(files ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${group}.cpp)
  list(JOIN files "|" joined)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DGROUP=${group} "-DFILES=${files}" -P ${FIELDLENS_EMBED_SCRIPT}
    DEPENDS ${files} ${FIELDLENS_EMBED_SCRIPT}
    COMMENT "Embedding ${group}"
    VERBATIM)
  set(FIELDLENS_EMBED_${group} ${out} PARENT_SCOPE)
endfunction()
file(GLOB FIELDLENS_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
file(GLOB FIELDLENS_SAMPLE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/sample/*.rcg.gz)
file(GLOB FIELDLENS_FORMATION_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/formations/*.json)
file(GLOB FIELDLENS_XG_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/xg/*.json)
fieldlens_embed(shaders ${FIELDLENS_SHADER_FILES})
fieldlens_embed(samples ${FIELDLENS_SAMPLE_FILES})
fieldlens_embed(formations ${FIELDLENS_FORMATION_FILES})
fieldlens_embed(xg_models ${FIELDLENS_XG_FILES})

add_library(fieldlens_embedded STATIC embed/embedded_files.cpp
            ${FIELDLENS_EMBED_shaders} ${FIELDLENS_EMBED_samples} ${FIELDLENS_EMBED_formations}
            ${FIELDLENS_EMBED_xg_models})
target_include_directories(fieldlens_embedded PUBLIC ${PROJECT_SOURCE_DIR})

# ---- the shots of game logs and their summary: `fieldlens analyse` and the Analysis panel ----
add_library(fieldlens_analysis STATIC analysis/shot_rows.cpp analysis/log_analysis.cpp)
target_include_directories(fieldlens_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_analysis PUBLIC fieldlens_monitor fieldlens_model fieldlens_embedded
                      PRIVATE fieldlens_warnings)

# ---- view logic, no GL ----
add_library(fieldlens_view STATIC
  view/field_transform.cpp
  view/view_state.cpp
  view/playback.cpp
  view/picking.cpp
  view/timeline_source.cpp
  view/game_loading.cpp
  view/what_if_editor.cpp
  view/what_if_analysis.cpp
  view/decision_series.cpp
  view/decision_strip.cpp
  view/what_if_apply.cpp
  view/shortcuts.cpp
  view/menu_hints.cpp
  view/file_browser.cpp
  view/save_dialog.cpp
  view/formations.cpp
  view/decision_strip_owner.cpp
  view/measure_tool.cpp
  view/trails.cpp
  view/referee_commands.cpp
  view/shot_analysis.cpp
  view/shot_jump.cpp
  view/shot_marks.cpp
  view/agent_mind.cpp
  view/agent_mind_loader.cpp
  view/agent_search.cpp
  view/belief_errors.cpp
  view/xg_models.cpp
)
target_include_directories(fieldlens_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_view PUBLIC fieldlens_monitor fieldlens_model fieldlens_embedded fieldlens_analysis
                      fieldlens_agentlog PRIVATE fieldlens_warnings)

# ---- the field: GL + ImGui draw lists, used by the frame and the headless context ----
add_library(fieldlens_render STATIC
  render/gl.cpp
  render/field_renderer.cpp
  render/keep_freed_memory.cpp
  render/dirty_region.cpp
  render/partial_frame.cpp
  render/heatmap_inputs.cpp
  render/heatmap_renderer.cpp
  render/render_target.cpp
  render/pitch_composite.cpp
  render/field_legend.cpp
  render/heatmap_contours.cpp
  render/heatmap_values.cpp
  render/heatmap_changes.cpp
  render/heatmap_contour_paths.cpp
  render/cached_layers_inputs.cpp
  render/heatmap_layer.cpp
  render/pitch_control_inputs.cpp
  render/pitch_control_renderer.cpp
  render/bilinear_stretch.cpp
  render/pitch_control_layer.cpp
  render/field_renderer_pitch_control.cpp
  render/arcs_layer.cpp
  render/model_layers.cpp
  render/pitch_layer.cpp
  render/static_field_cache.cpp
  render/player_layers.cpp
  render/ghost_layer.cpp
  render/agent_layer.cpp
  render/belief_layer.cpp
  render/scoreboard_layer.cpp
  headless/egl_context.cpp
  headless/image.cpp
)
target_compile_definitions(fieldlens_render PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(fieldlens_render PUBLIC fieldlens_view fieldlens_embedded PkgConfig::IMGUI
                      OpenGL::OpenGL OpenGL::EGL ${CMAKE_DL_LIBS} PRIVATE fieldlens_warnings)

# ---- the panels ----
add_library(fieldlens_ui STATIC
  ui/main_menu.cpp
  ui/save_scene_dialog.cpp
  ui/timeline_panel.cpp
  ui/inspector_panel.cpp
  ui/player_types_panel.cpp
  ui/help_panel.cpp
  ui/field_menu.cpp
  ui/model_params_panel.cpp
  ui/heatmap_tooltip.cpp
  ui/pitch_hover.cpp
  ui/pitch_control_tooltip.cpp
  ui/side_panel.cpp
  ui/measure_overlay.cpp
  ui/trails_overlay.cpp
  ui/referee_menu.cpp
  ui/analysis_panel.cpp
  ui/agent_panel.cpp
)
target_link_libraries(fieldlens_ui PUBLIC fieldlens_render PRIVATE fieldlens_warnings)

# ---- the frame: field + panels + the frame's input; the headless renderer of it ----
add_library(fieldlens_frame STATIC
  frame/frame.cpp
  frame/shown_world.cpp
  frame/field_mouse.cpp
  frame/shortcut_keys.cpp
  frame/trail_cache.cpp
  headless/headless_renderer.cpp
)
target_link_libraries(fieldlens_frame PUBLIC fieldlens_ui PRIVATE fieldlens_warnings)

# ---- the GLFW window ----
add_library(fieldlens_gui STATIC
  gui/settings.cpp
  gui/game_session.cpp
  gui/scene_requests.cpp
  gui/server_apply.cpp
  gui/referee_reply.cpp
  gui/window.cpp
  gui/sub_buffer_present.cpp
  gui/present_plan.cpp
  gui/window_present.cpp
  gui/x_error_handler.cpp
  gui/glx_context.cpp
  gui/huge_pages.cpp
  gui/window_input.cpp
  gui/glfw_input.cpp
  gui/view_trace.cpp
  gui/driver_preload.cpp
  gui/compose_cache.cpp
  gui/shared_buffer_prefault.cpp
  gui/launch_tuning.cpp
  gui/launch_trace.cpp
  gui/window_setup.cpp
  gui/gl_window.cpp
  gui/window_loop.cpp
  gui/request_dispatch.cpp
  gui/analysis_requests.cpp
  gui/screenshot.cpp
  gui/debug_port.cpp
  gui/agent_session.cpp
)
target_link_libraries(fieldlens_gui PUBLIC fieldlens_frame fieldlens_monitor fieldlens_agentlog_live glfw nlohmann_json::nlohmann_json
                      PRIVATE OpenGL::GLX X11::X11 fieldlens_warnings)

# ---- the commands' bodies, callable in-process (tests, the end-to-end fuzz) ----
set(FIELDLENS_CLI_LIBRARY_SOURCES
  cli/cli_output.cpp
  cli/info_command.cpp
  cli/analyse_command.cpp
  cli/decide_command.cpp
  cli/decision_json.cpp
  cli/eval_command.cpp
  cli/render_command.cpp
  cli/bench_command.cpp
  cli/bench_registry.cpp
  cli/bench_app.cpp
  cli/bench_model.cpp
  cli/bench_monitor.cpp
  cli/bench_analyse.cpp
  cli/agentlog_command.cpp
)
add_library(fieldlens_cli STATIC ${FIELDLENS_CLI_LIBRARY_SOURCES})
target_link_libraries(fieldlens_cli PUBLIC fieldlens_frame fieldlens_scene fieldlens_monitor fieldlens_agentlog fieldlens_model
                      fieldlens_text CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE fieldlens_warnings)

# ---- the executable: main, the GUI and any other command file ----
file(GLOB FIELDLENS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(TRANSFORM FIELDLENS_CLI_LIBRARY_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM FIELDLENS_CLI_SOURCES ${FIELDLENS_CLI_LIBRARY_SOURCES})
add_executable(fieldlens ${FIELDLENS_CLI_SOURCES})
target_include_directories(fieldlens PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens PRIVATE fieldlens_cli fieldlens_gui fieldlens_frame fieldlens_monitor fieldlens_model CLI11::CLI11
                      nlohmann_json::nlohmann_json fieldlens_warnings)
target_compile_definitions(fieldlens PRIVATE FIELDLENS_VERSION="${PROJECT_VERSION}")

# ---- what `cpack -G DEB` puts in the package (packaging/, README "Install") ----
include(GNUInstallDirs)
install(TARGETS fieldlens RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${FIELDLENS_FORMATION_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/fieldlens/formations)
install(FILES ${FIELDLENS_SAMPLE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/fieldlens/sample)
install(FILES ${FIELDLENS_XG_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/fieldlens/xg)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/fieldlens.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/fieldlens.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/fieldlens.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
