#include "app/view/field_transform.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fieldlens::view {

double fit_scale(const Viewport& viewport, const model::FieldGeometry& field) {
  const double w = field.pitch_length + 2 * field.pitch_margin;
  const double h = field.pitch_width + 2 * field.pitch_margin;
  return std::max(1e-6, std::min(viewport.size.x() / w, viewport.size.y() / h));
}

FieldTransform::FieldTransform(const Viewport& viewport, const model::FieldGeometry& field,
                               const FieldCamera& camera)
    : viewport_(viewport),
      centre_(camera.centre),
      scale_(fit_scale(viewport, field) * camera.zoom),
      sign_(camera.swapped ? -1.0 : 1.0) {}

model::Vec2 FieldTransform::to_screen(const model::Vec2& p) const {
  return viewport_.centre() + sign_ * scale_ * (p - centre_);
}

model::Vec2 FieldTransform::to_field(const model::Vec2& s) const {
  return centre_ + (s - viewport_.centre()) / (sign_ * scale_);
}

double FieldTransform::screen_angle_rad(double field_deg) const {
  const double a = field_deg * std::numbers::pi / 180.0;
  return sign_ > 0 ? a : a + std::numbers::pi;
}

FieldCamera fit(FieldCamera camera) {
  camera.zoom = 1.0;
  camera.centre = model::Vec2::Zero();
  return camera;
}

FieldCamera zoom_about(const FieldCamera& camera, const Viewport& viewport,
                       const model::FieldGeometry& field, const model::Vec2& screen_point,
                       double factor) {
  const model::Vec2 anchor = FieldTransform(viewport, field, camera).to_field(screen_point);
  FieldCamera out = camera;
  out.zoom = std::clamp(camera.zoom * factor, kMinZoom, kMaxZoom);
  // Keep `anchor` under `screen_point`: centre = anchor - (s - c) / (sign * scale').
  const double sign = camera.swapped ? -1.0 : 1.0;
  const double scale = fit_scale(viewport, field) * out.zoom;
  out.centre = anchor - (screen_point - viewport.centre()) / (sign * scale);
  return out;
}

FieldCamera pan(const FieldCamera& camera, const Viewport& viewport,
                const model::FieldGeometry& field, const model::Vec2& screen_delta) {
  FieldCamera out = camera;
  const double sign = camera.swapped ? -1.0 : 1.0;
  out.centre -= screen_delta / (sign * fit_scale(viewport, field) * camera.zoom);
  return out;
}

FieldCamera swap_sides(FieldCamera camera) {
  camera.swapped = !camera.swapped;
  return camera;
}

}  // namespace fieldlens::view
