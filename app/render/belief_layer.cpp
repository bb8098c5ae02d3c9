// The belief layer: where the selected agent believed itself, the ball and the players at the
// shown cycle (its debug-server message, in the server's frame), as hollow markers with the
// count of cycles since each was seen, each joined by a thin line to the true object: the
// agent's error at a glance. Nothing without debug data or a selection.
#include <algorithm>
#include <cstdio>

#include "app/render/field_layers.h"
#include "app/view/agent_mind.h"

namespace fieldlens::render {
namespace {

constexpr ImU32 kTruthLine = IM_COL32(255, 255, 255, 150);
constexpr ImU32 kUnknown = IM_COL32(200, 200, 200, 255);
constexpr ImU32 kBallBelief = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kCountText = IM_COL32(255, 255, 255, 230);

struct Marker {
  model::Vec2 believed;
  std::optional<model::Vec2> truth;
  ImU32 colour;
  float radius;
  int count;  // cycles since seen; -1: not written
};

void draw_marker(const LayerContext& c, const Marker& m) {
  const ImVec2 s = to_im(c.transform.to_screen(m.believed));
  if (m.truth) c.draw.AddLine(s, to_im(c.transform.to_screen(*m.truth)), kTruthLine, 1.0f);
  c.draw.AddCircle(s, m.radius, m.colour, 16, 1.5f);
  if (m.count < 0) return;
  char text[12];
  std::snprintf(text, sizeof text, "%d", m.count);
  c.draw.AddText(ImVec2(s.x + m.radius + 1, s.y - m.radius - 9), kCountText, text);
}

std::optional<model::Vec2> truth_of(const model::WorldState& world, model::Side side, int unum) {
  if (unum < 1 || unum > model::kMaxPlayersPerSide) return std::nullopt;
  const model::Player& p = world.player(side, unum);
  return p.on_pitch() ? std::optional(p.position) : std::nullopt;
}

class BeliefLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "belief"; }
  void draw(const LayerContext& c) const override {
    if (!c.agent || !c.view.overlays[view::Overlay::Belief] || !c.view.selected) return;
    const model::PlayerRef me = *c.view.selected;
    const auto belief = c.agent->belief(me, c.world.cycle);
    if (!belief) return;
    const float r = static_cast<float>(std::max(4.0, c.transform.to_screen_length(0.9)));
    const model::Side them = model::opponent(me.side);
    for (const agentlog::PlayerBelief& p : belief->teammates)
      draw_marker(c, {p.pos, truth_of(c.world, me.side, p.unum), team_colour(me.side, false), r, p.counts.pos});
    for (const agentlog::PlayerBelief& p : belief->opponents)
      draw_marker(c, {p.pos, truth_of(c.world, them, p.unum), team_colour(them, false), r, p.counts.pos});
    for (const agentlog::PlayerBelief& p : belief->unknown) draw_marker(c, {p.pos, std::nullopt, kUnknown, r, p.counts.pos});
    if (belief->self)
      draw_marker(c, {belief->self->pos, truth_of(c.world, me.side, me.unum), team_colour(me.side, true), r + 2,
                      belief->self->counts.pos});
    if (belief->ball)
      draw_marker(c, {belief->ball->pos, c.world.ball.position, kBallBelief,
                      std::max(3.0f, static_cast<float>(c.transform.to_screen_length(0.5))), belief->ball->counts.pos});
    if (belief->target_point) {
      const ImVec2 t = to_im(c.transform.to_screen(*belief->target_point));
      c.draw.AddLine(ImVec2(t.x - 4, t.y - 4), ImVec2(t.x + 4, t.y + 4), team_colour(me.side, false), 1.5f);
      c.draw.AddLine(ImVec2(t.x - 4, t.y + 4), ImVec2(t.x + 4, t.y - 4), team_colour(me.side, false), 1.5f);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_belief_layer() { return std::make_unique<BeliefLayer>(); }

}  // namespace fieldlens::render
