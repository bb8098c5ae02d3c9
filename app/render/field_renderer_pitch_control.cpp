// The dominance and pitch-control overlays' part of the field renderer: their GPU pass and
// their composite, which takes the heatmap's place under the pitch (one field at a time; with
// both on, pitch control, whose P = 0.5 line is the dominance boundary).
#include "app/render/field_renderer.h"
#include "app/render/pitch_control_renderer.h"

namespace fieldlens::render {

void FieldRenderer::update_pitch_control(const FieldScene& scene) {
  const view::ViewState& view = scene.view;
  pitch_control_inputs_.reset();
  const bool control = view.overlays[view::Overlay::PitchControl];
  if ((!control && !view.overlays[view::Overlay::Dominance]) || !scene.has_shows) return;
  pitch_control_inputs_ = pitch_control_inputs(scene.world, scene.field, scene.types,
                                               control ? ControlField::PitchControl : ControlField::Dominance);
  pitch_control_inputs_->opacity = view.overlay_options.opacity;
  // The world changes every show while playing, and every frame of a drag: the coarse grid then.
  const bool moving = view.playing || view.what_if.dragging().has_value();
  pitch_control_inputs_->cell = moving ? kPitchControlCellPlaying : kPitchControlCell;
  // The source is chosen once for the context (GL_RENDERER), not every frame.
  if (!pitch_control_)
    pitch_control_ = std::make_unique<PitchControlRenderer>(cpu_control_field_ ? control_source_for_current_context()
                                                                               : ControlSource::Shader);
  pitch_control_->update(*pitch_control_inputs_);
}

void FieldRenderer::use_cpu_control_field(bool on) {
  if (on != cpu_control_field_) pitch_control_.reset();  // made again, from the other source, when next drawn
  cpu_control_field_ = on;
}

void FieldRenderer::compose_pitch_control(const FieldScene& scene, const view::FieldTransform& transform) {
  heatmap_under_cache_ = false;
  pitch_control_->compose(background_, pitch_rect(transform, scene.field), scene.view.camera.swapped);
  background_.heatmap_framebuffer = pitch_control_->composite_framebuffer();
  background_.heatmap_width = pitch_control_->composite_width();
  background_.heatmap_height = pitch_control_->composite_height();
  background_.heatmap_generation = pitch_control_->compose_count();
}

}  // namespace fieldlens::render
