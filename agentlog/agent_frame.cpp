#include "agentlog/agent_frame.h"

#include <cmath>

namespace agentlog {

double normalize_degrees(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

namespace {
// 0 - v, not -v: a turned 0 stays 0, not -0 (which prints as "-0.0000").
double turned(double v) { return 0.0 - v; }
model::Vec2 turned(const model::Vec2& p) { return {turned(p.x()), turned(p.y())}; }
}  // namespace

void to_server_frame(Shape& s, model::Side side) {
  if (side == model::Side::Left) return;
  s.x = turned(s.x);
  s.y = turned(s.y);
  s.x2 = turned(s.x2);
  s.y2 = turned(s.y2);
  s.x3 = turned(s.x3);
  s.y3 = turned(s.y3);
  if (s.kind == ShapeKind::Rect) {
    // (left, top) was negated above: the turned rectangle's top-left is the old bottom-right.
    s.x -= s.w;
    s.y -= s.h;
  }
  if (s.kind == ShapeKind::Arc || s.kind == ShapeKind::Sector) s.start = normalize_degrees(s.start + 180.0);
}

void to_server_frame(DebugView& view, model::Side side) {
  if (side == model::Side::Left) return;
  if (view.self) {
    view.self->pos = turned(view.self->pos);
    view.self->vel = turned(view.self->vel);
    view.self->body = normalize_degrees(view.self->body + 180.0);
  }
  if (view.ball) {
    view.ball->pos = turned(view.ball->pos);
    if (view.ball->vel) *view.ball->vel = turned(*view.ball->vel);
  }
  for (auto* list : {&view.teammates, &view.opponents, &view.unknown}) {
    for (PlayerBelief& p : *list) {
      p.pos = turned(p.pos);
      if (p.body) *p.body = normalize_degrees(*p.body + 180.0);
      if (p.pointing) *p.pointing = normalize_degrees(*p.pointing + 180.0);
    }
  }
  if (view.target_point) *view.target_point = turned(*view.target_point);
  for (Shape& s : view.shapes) to_server_frame(s, side);
}

std::optional<model::Side> side_of(const DebugView& view) {
  if (!view.self) return std::nullopt;
  return model::side_from_char(view.self->side);
}

}  // namespace agentlog
