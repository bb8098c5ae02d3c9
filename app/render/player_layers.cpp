// Players (discs in team colours, body direction, unum, goalie mark, cards, kick / tackle /
// collision rings, optional stamina bar and view cone, selection ring), the ball with where its
// velocity takes it, and the optional offside lines.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/render/field_layers.h"
#include "model/offside_line.h"

namespace fieldlens::render {
namespace {

constexpr double kBallDecay = 0.94;       // server default ball_decay
constexpr double kStaminaMax = 8000.0;    // server default stamina_max
constexpr double kViewConeLength = 20.0;  // metres drawn along each edge of the view cone

// The state of this cycle worth a flash: a ring in its colour around the disc.
std::optional<ImU32> state_ring(const model::Player& p) {
  namespace ps = model::player_state;
  if (p.state & (ps::kBallCollide | ps::kPlayerCollide | ps::kPostCollide)) return IM_COL32(255, 60, 60, 255);
  if (p.state & (ps::kTackle | ps::kTackleFault)) return IM_COL32(255, 90, 220, 255);
  if (p.state & (ps::kKick | ps::kKickFault)) return IM_COL32(120, 210, 255, 255);
  if (p.state & (ps::kCatch | ps::kCatchFault)) return IM_COL32(120, 255, 230, 255);
  return std::nullopt;
}

// A disc's fill whose edge an outline of 1 px or more is drawn over next: its anti-aliasing
// fringe would lie under the outline, so it is left out (the fringe is 2 of every 3 triangles
// of an anti-aliased fill; llvmpipe pays per triangle, and players are most of what a playing
// frame redraws).
void add_outlined_disc_fill(ImDrawList& draw, ImVec2 centre, float radius, ImU32 colour, int segments) {
  const ImDrawListFlags flags = draw.Flags;
  draw.Flags &= ~ImDrawListFlags_AntiAliasedFill;
  draw.AddCircleFilled(centre, radius, colour, segments);
  draw.Flags = flags;
}

void draw_view_cone(const LayerContext& c, const model::Player& p, ImVec2 s) {
  const double face = p.face_deg();
  const double half = p.view_width_deg / 2;
  const float len = static_cast<float>(c.transform.to_screen_length(kViewConeLength));
  const ImU32 colour = (team_colour(p.side, false) & 0x00FFFFFFu) | (110u << IM_COL32_A_SHIFT);
  for (double edge : {face - half, face + half}) {
    const double a = c.transform.screen_angle_rad(edge);
    c.draw.AddLine(s, ImVec2(s.x + len * static_cast<float>(std::cos(a)), s.y + len * static_cast<float>(std::sin(a))),
                   colour, 1.0f);
  }
}

class PlayersLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "players"; }
  void draw(const LayerContext& c) const override {
    const float r = static_cast<float>(std::max(4.5, c.transform.to_screen_length(0.75)));
    for (const model::Player& p : c.world.players) {
      if (!p.on_pitch()) continue;
      const ImVec2 s = to_im(c.transform.to_screen(p.position));
      const bool selected = c.view.selected && *c.view.selected == p.ref();
      if (c.view.show_view_cones) draw_view_cone(c, p, s);
      add_outlined_disc_fill(c.draw, s, r, team_colour(p.side, p.is_goalie()), 0);
      c.draw.AddCircle(s, r, p.is_goalie() ? IM_COL32(255, 255, 255, 255) : IM_COL32(0, 0, 0, 255), 0,
                       p.is_goalie() ? 2.0f : 1.0f);
      if (const auto ring = state_ring(p)) c.draw.AddCircle(s, r + 1.5f, *ring, 24, 2.0f);
      if (selected) c.draw.AddCircle(s, r + 3.0f, IM_COL32(255, 255, 255, 255), 24, 2.0f);
      if (p.state & (model::player_state::kYellowCard | model::player_state::kRedCard)) {
        const bool red = (p.state & model::player_state::kRedCard) != 0;
        const ImVec2 card0(s.x - r - 5.0f, s.y - r - 8.0f);
        c.draw.AddRectFilled(card0, ImVec2(card0.x + 5.0f, card0.y + 7.0f),
                             red ? IM_COL32(230, 30, 30, 255) : IM_COL32(250, 220, 30, 255));
      }
      const double a = c.transform.screen_angle_rad(p.body_deg);
      c.draw.AddLine(s, ImVec2(s.x + r * static_cast<float>(std::cos(a)), s.y + r * static_cast<float>(std::sin(a))),
                     IM_COL32(0, 0, 0, 255), 2.0f);
      char label[8];
      std::snprintf(label, sizeof label, "%d", p.unum);
      c.draw.AddText(ImVec2(s.x + r * 0.8f, s.y - r - 11.0f), IM_COL32(255, 255, 255, 255), label);
      if (c.view.show_stamina) {
        const float frac = static_cast<float>(std::clamp(p.stamina / kStaminaMax, 0.0, 1.0));
        const ImVec2 b0(s.x - r, s.y + r + 2.0f), b1(s.x + r, s.y + r + 5.0f);
        c.draw.AddRectFilled(b0, b1, IM_COL32(0, 0, 0, 200));
        const ImU32 fill = frac > 0.5f ? IM_COL32(60, 220, 60, 255)
                           : frac > 0.25f ? IM_COL32(240, 200, 40, 255) : IM_COL32(230, 50, 40, 255);
        c.draw.AddRectFilled(b0, ImVec2(b0.x + (b1.x - b0.x) * frac, b1.y), fill);
      }
      end_shape(c.draw);  // a ring flashing on this player shifts only this player's triangles
    }
  }
};

class BallLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "ball"; }
  void draw(const LayerContext& c) const override {
    const model::Ball& b = c.world.ball;
    const ImVec2 s = to_im(c.transform.to_screen(b.position));
    // Where the ball stops if nobody touches it: p + v / (1 - decay).
    const model::Vec2 rest = b.position + b.velocity / (1.0 - kBallDecay);
    if (b.velocity.squaredNorm() > 1e-8)
      c.draw.AddLine(s, to_im(c.transform.to_screen(rest)), IM_COL32(255, 255, 255, 160), 1.5f);
    const float r = static_cast<float>(std::max(3.5, c.transform.to_screen_length(c.field.ball_size * 3)));
    add_outlined_disc_fill(c.draw, s, r, IM_COL32(255, 255, 255, 255), 16);
    c.draw.AddCircle(s, r, IM_COL32(0, 0, 0, 255), 16, 1.0f);
  }
};

class OffsideLinesLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "offside-lines"; }
  void draw(const LayerContext& c) const override {
    if (!c.view.show_offside_lines) return;
    const double half_width = c.field.pitch_width / 2;
    for (model::Side attacking : {model::Side::Left, model::Side::Right}) {
      const double x = model::offside_line_x(c.world, attacking);
      // In the colour of the side the line holds back.
      c.draw.AddLine(to_im(c.transform.to_screen({x, -half_width})), to_im(c.transform.to_screen({x, half_width})),
                     team_colour(attacking, false), 1.0f);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_offside_lines_layer() { return std::make_unique<OffsideLinesLayer>(); }
std::unique_ptr<FieldLayer> make_players_layer() { return std::make_unique<PlayersLayer>(); }
std::unique_ptr<FieldLayer> make_ball_layer() { return std::make_unique<BallLayer>(); }

ImU32 team_colour(model::Side side, bool goalie) {
  if (side == model::Side::Left) return goalie ? IM_COL32(60, 200, 90, 255) : IM_COL32(255, 215, 0, 255);
  return goalie ? IM_COL32(200, 80, 220, 255) : IM_COL32(225, 45, 45, 255);
}

}  // namespace fieldlens::render
