// The agent drawings: the shapes the selected agent (or every agent, as a toggle) wrote to its
// librcsc debug log at the shown cycle, at the levels the Agent panel has on, in the server's
// frame (app/view/agent_mind.h turns a right-side agent's). Nothing without debug data.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/render/field_layers.h"
#include "app/view/agent_mind.h"
#include "text/safe_text.h"

namespace fieldlens::render {
namespace {

constexpr ImU32 kDefaultPen = IM_COL32(255, 255, 255, 230);
constexpr int kFillAlpha = 150;

std::optional<int> hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return std::nullopt;
}

// "#rrggbb", "#rgb" or one of the common SVG names (what librcsc teams write); the default pen
// for anything else.
ImU32 shape_colour(std::string_view text) {
  if (text.size() == 7 || text.size() == 4) {
    if (text[0] == '#') {
      int v[6] = {};
      bool ok = true;
      for (std::size_t i = 1; i < text.size(); ++i) {
        const auto d = hex_digit(text[i]);
        ok = ok && d;
        if (d) v[i - 1] = *d;
      }
      if (ok && text.size() == 7) return IM_COL32(v[0] * 16 + v[1], v[2] * 16 + v[3], v[4] * 16 + v[5], 255);
      if (ok) return IM_COL32(v[0] * 17, v[1] * 17, v[2] * 17, 255);
    }
  }
  struct Named {
    std::string_view name;
    ImU32 colour;
  };
  static constexpr std::array<Named, 14> kNames = {{
      {"red", IM_COL32(255, 0, 0, 255)},       {"green", IM_COL32(0, 128, 0, 255)},
      {"blue", IM_COL32(0, 0, 255, 255)},      {"yellow", IM_COL32(255, 255, 0, 255)},
      {"white", IM_COL32(255, 255, 255, 255)}, {"black", IM_COL32(0, 0, 0, 255)},
      {"cyan", IM_COL32(0, 255, 255, 255)},    {"magenta", IM_COL32(255, 0, 255, 255)},
      {"orange", IM_COL32(255, 165, 0, 255)},  {"gray", IM_COL32(128, 128, 128, 255)},
      {"grey", IM_COL32(128, 128, 128, 255)},  {"pink", IM_COL32(255, 192, 203, 255)},
      {"purple", IM_COL32(128, 0, 128, 255)},  {"lime", IM_COL32(0, 255, 0, 255)},
  }};
  for (const Named& n : kNames)
    if (n.name == text) return n.colour;
  return kDefaultPen;
}

ImU32 with_alpha(ImU32 colour, int alpha) {
  return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

// Points of the circle (x, y, r) from `start` over `span` degrees, on screen.
std::vector<ImVec2> arc_points(const view::FieldTransform& t, double x, double y, double r, double start, double span) {
  const int steps = std::clamp(static_cast<int>(std::abs(span) / 6.0) + 2, 2, 64);
  std::vector<ImVec2> out;
  for (int i = 0; i < steps; ++i) {
    const double a = (start + span * i / (steps - 1)) * 3.14159265358979323846 / 180.0;
    out.push_back(to_im(t.to_screen({x + r * std::cos(a), y + r * std::sin(a)})));
  }
  return out;
}

void draw_sector(ImDrawList& d, const view::FieldTransform& t, const agentlog::Shape& s, ImU32 colour) {
  const std::vector<ImVec2> outer = arc_points(t, s.x, s.y, s.r_max, s.start, s.span);
  const std::vector<ImVec2> inner = arc_points(t, s.x, s.y, s.r_min, s.start, s.span);
  if (s.fill) {
    for (std::size_t i = 0; i + 1 < outer.size(); ++i)
      d.AddQuadFilled(inner[i], outer[i], outer[i + 1], inner[i + 1], with_alpha(colour, kFillAlpha));
    return;
  }
  std::vector<ImVec2> ring(outer);
  ring.insert(ring.end(), inner.rbegin(), inner.rend());
  d.AddPolyline(ring.data(), static_cast<int>(ring.size()), colour, ImDrawFlags_Closed, 1.0f);
}

void draw_shape(ImDrawList& d, const view::FieldTransform& t, const agentlog::Shape& s) {
  using agentlog::ShapeKind;
  const ImU32 colour = shape_colour(s.color);
  const ImU32 fill = with_alpha(colour, kFillAlpha);
  const auto at = [&](double x, double y) { return to_im(t.to_screen({x, y})); };
  const ImVec2 p = at(s.x, s.y);
  switch (s.kind) {
    case ShapeKind::Point: d.AddCircleFilled(p, 2.0f, colour, 8); break;
    case ShapeKind::Line: d.AddLine(p, at(s.x2, s.y2), colour, 1.0f); break;
    case ShapeKind::Arc: {
      const std::vector<ImVec2> pts = arc_points(t, s.x, s.y, s.r, s.start, s.span);
      d.AddPolyline(pts.data(), static_cast<int>(pts.size()), colour, ImDrawFlags_None, 1.0f);
      break;
    }
    case ShapeKind::Circle: {
      const float r = std::max(1.0f, static_cast<float>(t.to_screen_length(s.r)));
      if (s.fill) d.AddCircleFilled(p, r, fill, 24);
      else d.AddCircle(p, r, colour, 24, 1.0f);
      break;
    }
    case ShapeKind::Triangle:
      if (s.fill) d.AddTriangleFilled(p, at(s.x2, s.y2), at(s.x3, s.y3), fill);
      else d.AddTriangle(p, at(s.x2, s.y2), at(s.x3, s.y3), colour, 1.0f);
      break;
    case ShapeKind::Rect: {
      const ImVec2 a = p, b = at(s.x + s.w, s.y), c = at(s.x + s.w, s.y + s.h), e = at(s.x, s.y + s.h);
      if (s.fill) d.AddQuadFilled(a, b, c, e, fill);
      else d.AddQuad(a, b, c, e, colour, 1.0f);
      break;
    }
    case ShapeKind::Sector: draw_sector(d, t, s, colour); break;
    case ShapeKind::Text: {
      const std::string text = text::valid_utf8(s.text);  // the agent's bytes: ImGui wants UTF-8
      d.AddText(p, colour, text.data(), text.data() + text.size());
      break;
    }
  }
}

class AgentLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "agent"; }
  void draw(const LayerContext& c) const override {
    if (!c.agent || !c.view.overlays[view::Overlay::Agent]) return;
    const auto one = [&](model::PlayerRef ref) {
      for (const agentlog::Shape& s : c.agent->cycle(ref, c.world.cycle, c.view.agent_levels).shapes)
        draw_shape(c.draw, c.transform, s);
    };
    if (c.view.agent_every_player) {
      for (const view::AgentPlayer& p : c.agent->players())
        if (p.player.unum <= model::kMaxPlayersPerSide) one(p.player);
    } else if (c.view.selected) {
      one(*c.view.selected);
    }
  }
};

}  // namespace

std::unique_ptr<FieldLayer> make_agent_layer() { return std::make_unique<AgentLayer>(); }

}  // namespace fieldlens::render
