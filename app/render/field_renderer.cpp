#include "app/render/field_renderer.h"

#include "imgui.h"

#include "app/render/heatmap_contours.h"
#include "app/render/heatmap_renderer.h"
#include "app/render/pitch_control_renderer.h"
#include "app/render/static_field_cache.h"
#include "app/view/xg_models.h"

namespace fieldlens::render {

FieldRenderer::FieldRenderer() : layers_(default_layers()) {}
FieldRenderer::~FieldRenderer() = default;

void FieldRenderer::draw(const FieldScene& scene) {
  update_pitch_control(scene);
  update_heatmap(scene);
  const view::FieldTransform transform(scene.viewport, scene.field, scene.view.camera);
  choose_background(scene, transform);
  draw_layers(scene, transform);
}

void FieldRenderer::update_heatmap(const FieldScene& scene) {
  const view::ViewState& view = scene.view;
  heatmap_inputs_.reset();
  if (!view.overlays[view::Overlay::Heatmap] || !scene.has_shows || pitch_control_inputs_) return;
  const model::ModelParams params = view::model_params(view);
  if (view.overlay_options.heatmap_field == view::HeatmapField::Defensive)
    heatmap_inputs_ = defensive_inputs(scene.field, defending_side(scene.world, view.selected), params);
  else if (view.overlay_options.heatmap_field == view::HeatmapField::Xg)
    heatmap_inputs_ = xg_inputs(scene);
  else
    heatmap_inputs_ = heatmap_inputs(scene.world, scene.field, scene.types, view.selected, params);
  if (!heatmap_inputs_) return;
  heatmap_inputs_->log_scale = view.overlay_options.log_scale;
  heatmap_inputs_->opacity = view.overlay_options.opacity;
  heatmap_inputs_->cell = view.playing ? kHeatmapCellPlaying : kHeatmapCell;
  if (!heatmap_) heatmap_ = std::make_unique<HeatmapRenderer>();
  heatmap_->update(*heatmap_inputs_);
  if (!contours_) contours_ = std::make_unique<HeatmapContours>();
  contours_->update(*heatmap_inputs_, view.overlay_options.contour_levels, params.shoot_threshold);
}

// The xG field for the S field's shooter, with the view's model (none without one).
std::optional<HeatmapInputs> FieldRenderer::xg_inputs(const FieldScene& scene) const {
  const model::XgModel* model = view::xg_model_for(scene.view);
  if (!model) return std::nullopt;
  // The goalie's reach stays rcssserver's default catchable_area_l (1.2 m): the scene has no server parameters.
  return xg_heatmap_inputs(scene.world, scene.field, scene.types, scene.view.selected, view::model_params(scene.view),
                           *model);
}

// The pitch lines and the overlays drawn before the players (heatmap legend and contours,
// zones, arcs, gradient, trust) go to a list of their own that the static field cache
// draws under everything (draw_background). While the world is still, all of that list is
// cached, so a paused frame with every overlay on costs about what one without them does;
// while playing, what moves with the world (LayerContext::moving: contours, the shooter's
// arc, trust links) is drawn over the cached rest (lines, zones, the goal's arcs, the
// gradient grid) each frame. The heatmap, which lies under the cached rest and changes
// every show while playing, is then blended under the cache's pixels in one pass over the
// pitch (HeatmapRenderer::compose_under) instead of those triangles being drawn again.
void FieldRenderer::choose_background(const FieldScene& scene, const view::FieldTransform& transform) {
  background_ = field_background(transform, scene.field);
  pitch_cached_ = static_field_wanted_;
  heatmap_under_cache_ = pitch_cached_ && heatmap_inputs_ && scene.view.playing;
  if (pitch_control_inputs_) {
    compose_pitch_control(scene, transform);
  } else if (heatmap_under_cache_) {
    background_.pitch_transparent = true;
    heatmap_pitch_ = pitch_rect(transform, scene.field);
    heatmap_swapped_ = scene.view.camera.swapped;
  } else if (heatmap_inputs_ && !pitch_cached_) {
    background_.heatmap_direct = heatmap_.get();
    background_.heatmap_pitch = pitch_rect(transform, scene.field);
    background_.heatmap_swapped = scene.view.camera.swapped;
    const std::array<float, 6> key = {static_cast<float>(heatmap_->render_count()), background_.heatmap_pitch.x0,
                                      background_.heatmap_pitch.y0, background_.heatmap_pitch.x1,
                                      background_.heatmap_pitch.y1, background_.heatmap_swapped ? 1.0f : 0.0f};
    if (key != direct_key_) ++direct_generation_;
    direct_key_ = key;
    background_.heatmap_generation = direct_generation_;
    background_.heatmap_render = heatmap_->render_count();
    background_.heatmap_changes = heatmap_->changes();
    background_.heatmap_width = heatmap_->width();
    background_.heatmap_height = heatmap_->height();
  } else if (heatmap_inputs_) {
    heatmap_->compose(background_, pitch_rect(transform, scene.field), scene.view.camera.swapped);
    background_.heatmap_framebuffer = heatmap_->composite_framebuffer();
    background_.heatmap_width = heatmap_->composite_width();
    background_.heatmap_height = heatmap_->composite_height();
    background_.heatmap_generation = heatmap_->compose_count();
  }
}

void FieldRenderer::draw_layers(const FieldScene& scene, const view::FieldTransform& transform) {
  const view::ViewState& view = scene.view;
  ImDrawList& draw = *ImGui::GetBackgroundDrawList();
  const ImVec2 clip0 = to_im(scene.viewport.origin), clip1 = to_im(scene.viewport.origin + scene.viewport.size);
  draw.PushClipRect(clip0, clip1, true);
  const HeatmapRenderer* heatmap = heatmap_inputs_ ? heatmap_.get() : nullptr;
  const HeatmapInputs* inputs = heatmap_inputs_ ? &*heatmap_inputs_ : nullptr;
  const HeatmapContours* contours = heatmap_inputs_ ? contours_.get() : nullptr;
  const PitchControlInputs* control = pitch_control_inputs_ ? &*pitch_control_inputs_ : nullptr;
  const std::vector<ContourPath>* boundary = control ? &pitch_control_->boundary() : nullptr;
  const LayerContext context{scene.world, scene.field, scene.types, transform, view, draw, draw,
                             scene.live_status, heatmap, inputs, &scene.recorded, contours, control, boundary, scene.agent};
  const bool overlays_cached = pitch_cached_ && !view.playing;
  const auto cached = [&](std::string_view name) {
    return pitch_cached_ && (name == "pitch-lines" || name == "heatmap" || name == "zones" || name == "arcs" ||
                             name == "gradient" || name == "trust");
  };
  // Paused, with the same inputs as the last frame the cached layers would draw the same list
  // again: keep it (a static frame with every overlay on then costs what one without does).
  std::optional<CachedLayersInputs> kept;
  if (overlays_cached) kept = cached_layers_inputs(scene, draw);
  const bool keep_list = kept && kept_inputs_ && *kept == *kept_inputs_;
  kept_inputs_ = std::move(kept);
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
  const LayerContext pitch_context{scene.world, scene.field, scene.types, transform, view, under_players,
                                   overlays_cached ? under_players : draw, scene.live_status, heatmap, inputs,
                                   &scene.recorded, contours, control, boundary, scene.agent};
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
}

void FieldRenderer::draw_background(int framebuffer_width, int framebuffer_height, float scale) {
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

CachedLayersInputs FieldRenderer::cached_layers_inputs(const FieldScene& scene, const ImDrawList& draw) const {
  const view::ViewState& view = scene.view;
  CachedLayersInputs in;
  in.world = scene.world;
  in.field = scene.field;
  in.types = scene.types;
  in.camera = view.camera;
  in.viewport_origin = scene.viewport.origin;
  in.viewport_size = scene.viewport.size;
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

}  // namespace fieldlens::render
