// Team names, score, play mode, cycle and game clock (and the live status) at the top.
#include <cstdio>
#include <string>

#include "app/render/field_layers.h"
#include "app/view/playback.h"
#include "text/safe_text.h"

namespace fieldlens::render {
namespace {

// A log's team name is any bytes, of any length: shown safe and at most this long.
constexpr std::size_t kTeamNameShownBytes = 40;

std::string team_label(const model::Team& t, const char* fallback) {
  return t.name.empty() ? fallback : text::shortened(text::terminal_safe(t.name), kTeamNameShownBytes);
}

class ScoreboardLayer final : public FieldLayer {
 public:
  std::string_view name() const override { return "scoreboard"; }
  void draw(const LayerContext& c) const override {
    const std::string line = scoreboard_text(c.world, c.live_status);
    const auto& vp = c.transform.viewport();
    const ImVec2 size = ImGui::CalcTextSize(line.c_str());
    const float x = static_cast<float>(vp.origin.x() + (vp.size.x() - size.x) / 2);
    const float y = static_cast<float>(vp.origin.y()) + 4.0f;
    c.draw.AddRectFilled(ImVec2(x - 10, y - 2), ImVec2(x + size.x + 10, y + size.y + 4), IM_COL32(0, 0, 0, 170), 4.0f);
    // Team colour swatches beside the names.
    c.draw.AddRectFilled(ImVec2(x - 8, y + 2), ImVec2(x - 3, y + size.y), team_colour(model::Side::Left, false));
    c.draw.AddRectFilled(ImVec2(x + size.x + 3, y + 2), ImVec2(x + size.x + 8, y + size.y), team_colour(model::Side::Right, false));
    c.draw.AddText(ImVec2(x, y + 1), IM_COL32(255, 255, 255, 255), line.c_str());
  }
};

}  // namespace

std::string scoreboard_text(const model::WorldState& w, std::string_view live_status) {
  const model::Team& l = w.team(model::Side::Left);
  const model::Team& r = w.team(model::Side::Right);
  const std::string_view mode = model::play_mode_name(w.play_mode);
  std::string line = team_label(l, "(left)") + "  " + std::to_string(l.score) + " : " +
                     std::to_string(r.score) + "  " + team_label(r, "(right)");
  if (l.penalties || r.penalties) {
    char pen[48];
    std::snprintf(pen, sizeof pen, "  (pen %d:%d)", l.penalties ? l.penalties->scored : 0,
                  r.penalties ? r.penalties->scored : 0);
    line += pen;
  }
  line += "   ";
  line += mode.empty() ? "-" : std::string(mode);
  line += "   cycle " + std::to_string(w.cycle) + "   " + view::game_clock(w.cycle);
  if (!live_status.empty()) line += "   |  " + text::terminal_safe(live_status);
  return line;
}

std::unique_ptr<FieldLayer> make_scoreboard_layer() { return std::make_unique<ScoreboardLayer>(); }

std::unique_ptr<FieldLayer> make_pitch_lines_layer();
std::unique_ptr<FieldLayer> make_heatmap_layer();
std::unique_ptr<FieldLayer> make_pitch_control_layer();
std::unique_ptr<FieldLayer> make_arcs_layer();
std::unique_ptr<FieldLayer> make_gradient_layer();
std::unique_ptr<FieldLayer> make_decisions_layer();
std::unique_ptr<FieldLayer> make_zones_layer();
std::unique_ptr<FieldLayer> make_trust_layer();
std::unique_ptr<FieldLayer> make_offside_lines_layer();
std::unique_ptr<FieldLayer> make_players_layer();
std::unique_ptr<FieldLayer> make_ball_layer();
std::unique_ptr<FieldLayer> make_ghost_layer();
std::unique_ptr<FieldLayer> make_agent_layer();
std::unique_ptr<FieldLayer> make_belief_layer();

std::vector<std::unique_ptr<FieldLayer>> default_layers() {
  std::vector<std::unique_ptr<FieldLayer>> layers;
  layers.push_back(make_heatmap_layer());
  layers.push_back(make_pitch_lines_layer());
  layers.push_back(make_zones_layer());
  layers.push_back(make_arcs_layer());
  layers.push_back(make_gradient_layer());
  layers.push_back(make_trust_layer());
  layers.push_back(make_offside_lines_layer());
  layers.push_back(make_ghost_layer());
  layers.push_back(make_players_layer());
  layers.push_back(make_ball_layer());
  layers.push_back(make_decisions_layer());
  layers.push_back(make_agent_layer());
  layers.push_back(make_belief_layer());
  layers.push_back(make_scoreboard_layer());
  // Last: drawn into the frame's own list whether or not the static field cache holds the rest.
  layers.push_back(make_pitch_control_layer());
  return layers;
}

ImVec2 to_im(const model::Vec2& v) { return ImVec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

void end_shape(ImDrawList& draw) {
  if (!draw.CmdBuffer.empty() && draw.CmdBuffer.back().ElemCount > 0) draw.AddDrawCmd();
}

}  // namespace fieldlens::render
