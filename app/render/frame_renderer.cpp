#include "app/render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "imgui.h"

#include "app/render/cached_layers_inputs.h"
#include "app/render/heatmap_contours.h"
#include "app/render/heatmap_renderer.h"
#include "app/render/keep_freed_memory.h"
#include "app/render/static_field_cache.h"
#include "app/ui/panels.h"
#include "app/view/keys.h"
#include "app/view/picking.h"
#include "app/view/playback.h"

namespace fieldlens::render {
namespace {

model::Vec2 to_vec(ImVec2 v) { return {v.x, v.y}; }

bool pressed(int key) { return ImGui::IsKeyPressed(key, true); }

}  // namespace

FrameRenderer::FrameRenderer() : layers_(default_layers()) { keep_freed_memory(); }
FrameRenderer::~FrameRenderer() = default;

const model::WorldState& FrameRenderer::fetch_world(const view::ShowSource& source, std::size_t index) {
  if (source.size() == 0) {
    if (cached_index_) recorded_changed_ = true;
    recorded_ = model::WorldState{};
    cached_index_.reset();
    return recorded_;
  }
  index = std::min(index, source.size() - 1);
  if (!cached_index_ || *cached_index_ != index || cached_revision_ != source.revision()) {
    recorded_ = source.world(index);
    cached_index_ = index;
    cached_revision_ = source.revision();
    recorded_changed_ = true;
  }
  return recorded_;
}

// The one place the shown world is made: the recorded show with the what-if layer over it.
void FrameRenderer::apply_what_if(const view::ViewState& view) {
  if (!recorded_changed_ && applied_revision_ == view.what_if.revision()) return;
  const model::WhatIfLayer& layer = view.what_if.layer();
  world_ = layer.empty() ? recorded_ : layer.apply(recorded_);
  applied_revision_ = view.what_if.revision();
  recorded_changed_ = false;
}

void FrameRenderer::handle_what_if_keys(view::ViewState& view) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  namespace k = view::keys;
  if (pressed(k::kEscape)) {
    if (io.KeyShift) {
      if (view.selected) view.what_if.reset(model::ObjectRef::of(*view.selected));
    } else {
      view.what_if.reset_all();
    }
  }
  if (pressed(k::kDelete) && view.selected && world_.player(view.selected->side, view.selected->unum).on_pitch()) {
    view.what_if.remove(*view.selected);
    view.selected.reset();
  }
  if (io.KeyCtrl && pressed(k::letter('Z'))) view.what_if.undo();
  if (io.KeyCtrl && pressed(k::letter('Y'))) view.what_if.redo();
}

void FrameRenderer::handle_shortcuts(view::ViewState& view, const view::ShowSource& source,
                                     UiRequests& requests) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  namespace k = view::keys;
  const std::size_t size = source.size();
  const bool ctrl = io.KeyCtrl;
  const auto zoom_about_centre = [&](view::ViewState& v, double factor) {
    v.camera = view::zoom_about(v.camera, field_viewport_, source.geometry(), field_viewport_.centre(), factor);
  };
  if (pressed(k::kSpace)) {
    if (!view.playing && size > 0 && view.current + 1 >= size) view.current = 0;  // replay
    view.playing = !view.playing && size > 1;
  }
  if (pressed(k::kRight)) view::step(view, ctrl ? 10 : 1, size);
  if (pressed(k::kLeft)) view::step(view, ctrl ? -10 : -1, size);
  if (pressed(k::kHome)) view::seek(view, 0, size);
  if (pressed(k::kEnd)) view::seek(view, size == 0 ? 0 : size - 1, size);
  if (ctrl && pressed(k::kUp)) view::change_speed(view, +1);
  if (ctrl && pressed(k::kDown)) view::change_speed(view, -1);
  if (pressed(k::letter('G'))) {
    const auto marks = source.marks();
    const auto target = ctrl ? view::previous_goal(marks, view.current) : view::next_goal(marks, view.current);
    if (target) {
      view.playing = false;
      view::seek(view, *target, size);
    }
  }
  if (pressed(k::letter('I'))) view.camera = view::fit(view.camera);
  if (pressed(k::letter('Z')) && !ctrl) zoom_about_centre(view, 1.25);
  if (pressed(k::letter('X')) && !ctrl) zoom_about_centre(view, 1 / 1.25);
  if (pressed(k::letter('S')) && !ctrl) view.show_stamina = !view.show_stamina;
  if (pressed(k::letter('R')) && ctrl) view.camera = view::swap_sides(view.camera);
  if (pressed(k::letter('V'))) view.show_view_cones = !view.show_view_cones;
  if (pressed(k::letter('O')) && !ctrl) view.show_offside_lines = !view.show_offside_lines;
  if (pressed(k::letter('O')) && ctrl) view.show_open_dialog = true;
  // A: the player nearest the ball, L / R: the left / right team's; the same key again stops.
  const auto toggle_auto_select = [&](std::optional<model::Side> side) {
    const bool same = view.auto_select && view.auto_select_side == side;
    view.auto_select = !same;
    view.auto_select_side = side;
  };
  if (pressed(k::letter('A'))) toggle_auto_select(std::nullopt);
  if (pressed(k::letter('L')) && !ctrl) toggle_auto_select(model::Side::Left);
  if (pressed(k::letter('R')) && !ctrl) toggle_auto_select(model::Side::Right);
  // F2..F7: the overlays in the View menu's order.
  for (std::size_t i = 0; i < view::kOverlayNames.size(); ++i) {
    const auto overlay = static_cast<view::Overlay>(i);
    if (pressed(k::function_key(2 + static_cast<int>(i))) && view::overlay_implemented(overlay))
      view.overlays.set(overlay, !view.overlays[overlay]);
  }
  if (pressed(k::kF11)) requests.toggle_full_screen = true;
  if (pressed(k::letter('U'))) {
    view.selected.reset();
    view.auto_select = false;
  }
  if (ctrl && pressed(k::letter('H'))) view.show_player_types = !view.show_player_types;
  if (ctrl && pressed(k::letter('K'))) requests.kick_off = true;
  if (ctrl && pressed(k::letter('L'))) {
    view.follow_live = true;
    if (size > 0) view.current = size - 1;
  }
  if (pressed(k::kF1)) view.show_help = !view.show_help;
  // 1..9, 0, - select unum 1..11 (Ctrl: the right team).
  for (int unum = 1; unum <= 11; ++unum) {
    const int key = unum <= 9 ? k::kDigit0 + unum : unum == 10 ? k::kDigit0 : k::kMinus;
    if (pressed(key)) {
      view.selected = model::PlayerRef{ctrl ? model::Side::Right : model::Side::Left, unum};
      view.auto_select = false;
    }
  }
}

void FrameRenderer::handle_field_mouse(view::ViewState& view, const model::FieldGeometry& field) {
  const ImGuiIO& io = ImGui::GetIO();
  const model::Vec2 mouse = to_vec(io.MousePos);
  const bool over_field = field_viewport_.contains(mouse) && !io.WantCaptureMouse;
  const view::FieldTransform t(field_viewport_, field, view.camera);
  view::WhatIfEditor& edit = view.what_if;
  // The wheel turns a dragged player's body (15 degrees a notch) instead of zooming.
  if (edit.dragging() && io.MouseWheel != 0.0f) edit.rotate(15.0 * io.MouseWheel);
  else if (over_field && io.MouseWheel != 0.0f)
    view.camera = view::zoom_about(view.camera, field_viewport_, field, mouse, std::pow(1.15, io.MouseWheel));
  if (over_field && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle)))
    dragging_field_ = true;
  if (!io.MouseDown[ImGuiMouseButton_Right] && !io.MouseDown[ImGuiMouseButton_Middle]) dragging_field_ = false;
  // A right click that did not pan opens the field menu (add / remove players) there.
  if (over_field && ImGui::IsMouseReleased(ImGuiMouseButton_Right) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Right] < 16.0f) {
    field_menu_at_ = t.to_field(mouse);
    field_menu_player_ = view::pick_player(world_, t, mouse, std::max(12.0, t.to_screen_length(1.5)));
    ImGui::OpenPopup(ui::kFieldMenuId);
  }
  if (dragging_field_ && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
    view.camera = view::pan(view.camera, field_viewport_, field, to_vec(io.MouseDelta));
  // Left button: a click selects the player under it (grass: unselects); a drag moves the
  // grabbed player or ball in the what-if layer and keeps the selection, so a defender can be
  // moved while the selected shooter's heatmap and decision follow. Release ends the gesture.
  if (over_field && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const double reach = std::max(12.0, t.to_screen_length(1.5));
    const double ball_reach = std::max(7.0, t.to_screen_length(0.6));
    const auto object = view::pick_object(world_, t, mouse, ball_reach, reach);
    view.auto_select = false;
    press_moved_ = false;
    if (object) edit.begin_drag(*object, t.to_field(mouse), world_);
    else view.selected.reset();
  }
  if (edit.dragging()) {
    if (!io.MouseDown[ImGuiMouseButton_Left]) {
      const model::ObjectRef object = *edit.dragging();
      edit.end_drag();
      if (!press_moved_ && !object.is_ball) view.selected = object.player;
    } else if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
      edit.drag_to(t.to_field(mouse));
      press_moved_ = true;
    }
  }
}

void FrameRenderer::draw_background(int framebuffer_width, int framebuffer_height, float scale) {
  if (!pitch_cached_) {
    clear_field_background(background_, framebuffer_height, scale);
    return;
  }
  if (!static_field_) static_field_ = std::make_unique<StaticFieldCache>();
  static_field_->draw(background_, *pitch_lines_, ImGui::GetIO().DisplaySize, framebuffer_width, framebuffer_height,
                      scale);
  if (heatmap_under_cache_)
    heatmap_->compose_under(background_, heatmap_pitch_, heatmap_swapped_, framebuffer_height, scale);
}

CachedLayersInputs FrameRenderer::cached_layers_inputs(const view::ViewState& view, const model::FieldGeometry& field,
                                                       const model::PlayerTypes& types, const ImDrawList& draw) const {
  CachedLayersInputs in;
  in.world = world_;
  in.field = field;
  in.types = types;
  in.camera = view.camera;
  in.viewport_origin = field_viewport_.origin;
  in.viewport_size = field_viewport_.size;
  in.selected = view.selected;
  in.overlays = view.overlays;
  in.overlay_options = view.overlay_options;
  in.params = view::model_params(view);
  if (const auto* formations = formations_for(view)) in.formations = *formations;
  in.heatmap = heatmap_inputs_;
  in.draw_flags = draw.Flags;
  in.font = ImGui::GetIO().Fonts->TexID;
  in.display_width = ImGui::GetIO().DisplaySize.x;
  in.display_height = ImGui::GetIO().DisplaySize.y;
  return in;
}

UiRequests FrameRenderer::draw(view::ViewState& view, const view::ShowSource& source, const FrameStatus& status) {
  const view::ViewState before = view;
  UiRequests requests;
  const ImGuiIO& io = ImGui::GetIO();
  const model::FieldGeometry field = source.geometry();
  const model::PlayerTypes types = source.player_types();
  const std::size_t size = source.size();
  if (status.live && view.follow_live && size > 0) view.current = size - 1;
  if (size > 0) view.current = std::min(view.current, size - 1);

  float top = 0, bottom = 0;
  if (view.show_ui) top = ui::main_menu(view, status, requests, open_path_buffer_, scene_path_buffer_);
  const bool strip = view.show_ui && view.show_decision_strip && status.decisions;
  if (view.show_ui) bottom = ui::kTimelineHeight + (strip ? ui::kDecisionStripHeight : 0.0f);
  field_viewport_ = view::Viewport{{0.0, top}, {io.DisplaySize.x, std::max(1.0f, io.DisplaySize.y - top - bottom)}};

  handle_shortcuts(view, source, requests);
  handle_what_if_keys(view);
  fetch_world(source, view.current);
  apply_what_if(view);
  handle_field_mouse(view, field);
  apply_what_if(view);  // this frame's drag reaches the heatmap, overlays and panels now
  if (view.auto_select) view.selected = view::nearest_to_ball(world_, view.auto_select_side);
  // Before anything reads the parameters, so an edit shows in the frame that made it.
  if (view.show_ui && view.show_model_panel) ui::model_params_panel(view);

  heatmap_inputs_.reset();
  if (view.overlays[view::Overlay::Heatmap] && size > 0) {
    const model::ModelParams params = view::model_params(view);
    if (view.overlay_options.heatmap_field == view::HeatmapField::Defensive)
      heatmap_inputs_ = defensive_inputs(field, defending_side(world_, view.selected), params);
    else
      heatmap_inputs_ = heatmap_inputs(world_, field, types, view.selected, params);
    if (heatmap_inputs_) {
      heatmap_inputs_->log_scale = view.overlay_options.log_scale;
      heatmap_inputs_->opacity = view.overlay_options.opacity;
      heatmap_inputs_->cell = view.playing ? kHeatmapCellPlaying : kHeatmapCell;
      if (!heatmap_) heatmap_ = std::make_unique<HeatmapRenderer>();
      heatmap_->update(*heatmap_inputs_);
      if (!contours_) contours_ = std::make_unique<HeatmapContours>();
      contours_->update(*heatmap_inputs_, view.overlay_options.contour_levels, params.shoot_threshold);
    }
  }

  const view::FieldTransform transform(field_viewport_, field, view.camera);
  background_ = field_background(transform, field);
  // The pitch lines and the overlays drawn before the players (heatmap legend and contours,
  // zones, arcs, gradient, trust) go to a list of their own that the static field cache
  // draws under everything (draw_background). While the world is still, all of that list is
  // cached, so a paused frame with every overlay on costs about what one without them does;
  // while playing, what moves with the world (LayerContext::moving: contours, the shooter's
  // arc, trust links) is drawn over the cached rest (lines, zones, the goal's arcs, the
  // gradient grid) each frame. The heatmap, which lies under the cached rest and changes
  // every show while playing, is then blended under the cache's pixels in one pass over the
  // pitch (HeatmapRenderer::compose_under) instead of those triangles being drawn again.
  pitch_cached_ = static_field_wanted_;
  heatmap_under_cache_ = pitch_cached_ && heatmap_inputs_ && view.playing;
  if (heatmap_under_cache_) {
    background_.pitch_transparent = true;
    heatmap_pitch_ = pitch_rect(transform, field);
    heatmap_swapped_ = view.camera.swapped;
  } else if (heatmap_inputs_) {
    heatmap_->compose(background_, pitch_rect(transform, field), view.camera.swapped);
    background_.heatmap_framebuffer = heatmap_->composite_framebuffer();
    background_.heatmap_width = heatmap_->composite_width();
    background_.heatmap_height = heatmap_->composite_height();
    background_.heatmap_generation = heatmap_->compose_count();
  }
  ImDrawList& draw = *ImGui::GetBackgroundDrawList();
  const ImVec2 clip0 = to_im(field_viewport_.origin), clip1 = to_im(field_viewport_.origin + field_viewport_.size);
  draw.PushClipRect(clip0, clip1, true);
  const LayerContext context{world_, field, types, transform, view, draw, draw, status.live_status,
                             heatmap_inputs_ ? heatmap_.get() : nullptr,
                             heatmap_inputs_ ? &*heatmap_inputs_ : nullptr, &recorded_,
                             heatmap_inputs_ ? contours_.get() : nullptr};
  const bool overlays_cached = pitch_cached_ && !view.playing;
  const auto cached = [&](std::string_view name) {
    return pitch_cached_ && (name == "pitch-lines" || name == "heatmap" || name == "zones" || name == "arcs" ||
                             name == "gradient" || name == "trust");
  };
  // Paused, with the same inputs as the last frame the cached layers would draw the same list
  // again: keep it (a static frame with every overlay on then costs what one without does).
  std::optional<CachedLayersInputs> inputs;
  if (overlays_cached) inputs = cached_layers_inputs(view, field, types, draw);
  const bool keep_list = inputs && kept_inputs_ && *inputs == *kept_inputs_;
  kept_inputs_ = std::move(inputs);
  if (!keep_list && pitch_cached_) ++cached_layers_drawn_;
  if (pitch_cached_ && !keep_list) {
    if (!pitch_lines_) pitch_lines_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
    pitch_lines_->_ResetForNewFrame();
    pitch_lines_->Flags = draw.Flags;  // the same anti-aliasing as ImGui's own lists
    pitch_lines_->PushTextureID(ImGui::GetIO().Fonts->TexID);
    pitch_lines_->PushClipRectFullScreen();
    pitch_lines_->PushClipRect(clip0, clip1, true);
  }
  ImDrawList& under_players = pitch_cached_ ? *pitch_lines_ : draw;
  const LayerContext pitch_context{world_, field, types, transform, view, under_players,
                                   overlays_cached ? under_players : draw, status.live_status, context.heatmap, context.heatmap_inputs, &recorded_,
                                   context.contours};
  for (const auto& layer : layers_) {
    if (!cached(layer->name())) {
      layer->draw(context);
      end_shape(draw);
    } else if (!keep_list) {
      layer->draw(pitch_context);
    }
  }
  draw.PopClipRect();
  if (pitch_cached_ && !keep_list) pitch_lines_->PopClipRect();

  scrubber_rect_ = {};
  decision_strip_rect_ = {};
  if (view.show_ui) {
    const auto marks = source.marks();
    const ui::ScrubberRect r = ui::timeline_panel(view, source, marks, status);
    scrubber_rect_ = {r.x, r.y, r.width, r.height};
    decision_strip_rect_ = {r.strip.x, r.strip.y, r.strip.width, r.strip.height};
    if (view.show_inspector && view.selected) ui::inspector_panel(view, world_, field, types);
    if (view.show_player_types) ui::player_types_panel(view, types);
    if (view.show_help) ui::help_panel(view);
    if (heatmap_inputs_) ui::heatmap_tooltip(*heatmap_inputs_, transform, field_viewport_, view.what_if.dragging().has_value());
  }
  ui::field_menu(view, world_, {field_menu_at_, field_menu_player_});

  view_changed_ = view.current != before.current || !(view.camera == before.camera) ||
                  view.selected != before.selected || !(view.overlays == before.overlays) ||
                  view.show_ui != before.show_ui || view.playing != before.playing ||
                  view.show_stamina != before.show_stamina || view.speed_step != before.speed_step ||
                  view.show_help != before.show_help || view.show_player_types != before.show_player_types ||
                  view.show_inspector != before.show_inspector ||
                  view.show_decision_strip != before.show_decision_strip ||
                  view.what_if.revision() != before.what_if.revision() || view.d_unit != before.d_unit ||
                  !(view.params == before.params) || !(view.overlay_options == before.overlay_options) ||
                  view.show_model_panel != before.show_model_panel ||
                  view.show_view_cones != before.show_view_cones ||
                  view.show_offside_lines != before.show_offside_lines;
  return requests;
}

}  // namespace fieldlens::render
