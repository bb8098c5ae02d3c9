// What-if ghosts: a faint marker where each edited object really is in the show, joined to
// where the edit put it. Draws nothing while the layer is empty (the default view).
#include <algorithm>

#include "app/render/field_layers.h"

namespace fieldlens::render {
namespace {

constexpr ImU32 kGhostFill = IM_COL32(255, 255, 255, 50);
constexpr ImU32 kGhostLine = IM_COL32(255, 255, 255, 110);

class GhostLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "ghosts"; }
  void draw(const LayerContext& c) const override {
    if (!c.recorded) return;
    const model::WhatIfLayer& layer = c.view.what_if.layer();
    if (layer.empty()) return;
    const float r = static_cast<float>(std::max(4.5, c.transform.to_screen_length(0.75)));
    for (const model::ObjectRef& o : layer.edited_objects()) {
      model::Vec2 was, now;
      float radius = r;
      if (o.is_ball) {
        was = c.recorded->ball.position;
        now = c.world.ball.position;
        radius = static_cast<float>(std::max(3.5, c.transform.to_screen_length(c.field.ball_size * 3)));
      } else {
        const model::Player& before = c.recorded->player(o.player.side, o.player.unum);
        if (!before.on_pitch()) continue;  // an added player has no ghost
        was = before.position;
        const model::Player& after = c.world.player(o.player.side, o.player.unum);
        now = after.on_pitch() ? after.position : was;  // removed: the ghost alone
      }
      const ImVec2 s = to_im(c.transform.to_screen(was));
      c.draw.AddCircleFilled(s, radius, kGhostFill, 24);
      c.draw.AddCircle(s, radius, kGhostLine, 24, 1.0f);
      if ((now - was).squaredNorm() > 1e-12) c.draw.AddLine(s, to_im(c.transform.to_screen(now)), kGhostLine, 1.0f);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_ghost_layer() { return std::make_unique<GhostLayer>(); }

}  // namespace fieldlens::render
