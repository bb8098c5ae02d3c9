#pragma once
// Field <-> screen mapping. Field: rcssserver's frame, metres, y down. Screen: pixels, y down.
// `FieldCamera` is what the user changes (zoom relative to "fit", the field point at the
// viewport's centre, side swap); `FieldTransform` is that camera applied to one viewport.
#include "model/field_geometry.h"
#include "model/vec2.h"

namespace fieldlens::view {

struct Viewport {
  model::Vec2 origin = model::Vec2::Zero();  // top-left, pixels
  model::Vec2 size{1280, 800};
  model::Vec2 centre() const { return origin + size / 2; }
  bool contains(const model::Vec2& p) const {
    return p.x() >= origin.x() && p.y() >= origin.y() && p.x() < origin.x() + size.x() &&
           p.y() < origin.y() + size.y();
  }
};

struct FieldCamera {
  double zoom = 1.0;                             // 1 = the pitch and its margin fit
  model::Vec2 centre = model::Vec2::Zero();      // field point shown at the viewport centre
  bool swapped = false;                          // rotate 180 degrees: right team attacks right
  bool operator==(const FieldCamera&) const = default;
};

inline constexpr double kMinZoom = 0.25;
inline constexpr double kMaxZoom = 40.0;

class FieldTransform {
 public:
  FieldTransform(const Viewport& viewport, const model::FieldGeometry& field, const FieldCamera& camera);

  model::Vec2 to_screen(const model::Vec2& field_point) const;
  model::Vec2 to_field(const model::Vec2& screen_point) const;
  double pixels_per_metre() const { return scale_; }
  double to_screen_length(double metres) const { return metres * scale_; }
  // The screen direction of a field angle (degrees, rcssserver's convention: 0 = +x, 90 = +y).
  double screen_angle_rad(double field_deg) const;
  const Viewport& viewport() const { return viewport_; }

 private:
  Viewport viewport_;
  model::Vec2 centre_;
  double scale_;
  double sign_;  // -1 when swapped
};

// Pixels per metre at zoom 1: the pitch plus its margin fits the viewport.
double fit_scale(const Viewport& viewport, const model::FieldGeometry& field);

// Camera operations, pure: each returns the new camera.
FieldCamera fit(FieldCamera camera);  // zoom 1, centred, keeps the side swap
// Zoom by `factor` keeping the field point under `screen_point` where it is.
FieldCamera zoom_about(const FieldCamera& camera, const Viewport& viewport,
                       const model::FieldGeometry& field, const model::Vec2& screen_point,
                       double factor);
// Move the picture by `screen_delta` pixels (a drag).
FieldCamera pan(const FieldCamera& camera, const Viewport& viewport,
                const model::FieldGeometry& field, const model::Vec2& screen_delta);
FieldCamera swap_sides(FieldCamera camera);

}  // namespace fieldlens::view
