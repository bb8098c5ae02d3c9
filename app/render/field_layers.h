#pragma once
// The field as an ordered list of named layers (soccerwindow2's painters): each draws one
// thing from (world, geometry, view config) into an ImDrawList, with no state of its own.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imgui.h"

#include "app/view/field_transform.h"
#include "app/view/formations.h"
#include "app/view/view_state.h"
#include "model/field_geometry.h"
#include "model/formation.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::view {
class AgentMind;
}

namespace fieldlens::render {

class HeatmapRenderer;
class HeatmapContours;
struct HeatmapInputs;
struct PitchControlInputs;
struct ContourPath;

struct LayerContext {
  const model::WorldState& world;
  const model::FieldGeometry& field;
  const model::PlayerTypes& types;
  const view::FieldTransform& transform;
  const view::ViewState& view;
  ImDrawList& draw;
  // What changes with the world at this show (contours, the shooter's arc, trust links): the
  // host may keep `draw` in its static field cache while playing and draw `moving` over it
  // every frame. Both are the same list when nothing is cached, or everything is (paused).
  ImDrawList& moving;
  std::string_view live_status;             // "connected to ..." / "" for a log
  const HeatmapRenderer* heatmap = nullptr;  // set when the heatmap overlay is on and ready
  const HeatmapInputs* heatmap_inputs = nullptr;
  const model::WorldState* recorded = nullptr;  // the show before what-if edits (ghosts)
  const HeatmapContours* contours = nullptr;     // with the heatmap: its contour lines
  const PitchControlInputs* pitch_control = nullptr;  // dominance / pitch_control on: what it shows
  const std::vector<ContourPath>* pitch_control_boundary = nullptr;  // its boundary line, field metres
  const view::AgentMind* agent = nullptr;        // the agents' debug data, when opened (agent / belief)
};

class FieldLayer {
 public:
  virtual ~FieldLayer() = default;
  virtual std::string_view name() const = 0;
  virtual void draw(const LayerContext& context) const = 0;
};

// heatmap, pitch-lines, zones, arcs, gradient, trust, ghosts (what-if), players, ball, decisions,
// scoreboard, the dominance / pitch-control legend: in drawing order.
std::vector<std::unique_ptr<FieldLayer>> default_layers();

// The scoreboard's line: team names (made safe for ImGui and shortened), score, penalties,
// play mode, cycle, game clock and the live status.
std::string scoreboard_text(const model::WorldState& world, std::string_view live_status);

ImVec2 to_im(const model::Vec2& v);
// Ends the shape just drawn with its own draw command (when it drew anything). The window's
// damage diff compares a frame's commands one by one, so a shape whose triangle count changes
// (a flashing kick ring, the ball's velocity line) then shifts only its own command's triangles,
// not those of every shape drawn after it in the same command.
void end_shape(ImDrawList& draw);
// The formations the layers use (app/view/formations.h, where they are parsed).
using view::default_formation;
using view::formations_for;
// The pitch's grass and margin are not drawn as quads: llvmpipe pays per blended pixel, and
// two quads covering the view cost as much as the rest of the frame. The host clears the
// framebuffer with the margin colour and, scissored, the pitch rectangle with the grass
// colour (clear_field_background), before drawing ImGui's lists.
inline constexpr float kFieldMargin[3] = {36 / 255.0f, 112 / 255.0f, 44 / 255.0f};
inline constexpr float kFieldGrass[3] = {44 / 255.0f, 132 / 255.0f, 52 / 255.0f};
struct ScreenRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, top-left origin
};
class HeatmapRenderer;
// Texels of the heatmap's texture, [x0, x1) x [y0, y1), row 0 first as uploaded.
struct TexelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
struct FieldBackground {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the pitch on screen (pixels, top-left origin), clipped
  // When set, the heatmap over the grass (HeatmapRenderer::compose), copied in place of the
  // grass clear: the heatmap costs a copy per frame, not a blended full-pitch quad.
  unsigned heatmap_framebuffer = 0;
  int heatmap_width = 0, heatmap_height = 0;
  int heatmap_generation = 0;  // HeatmapRenderer::compose_count: the composite's contents changed
  // Or, when set (the window: no static field cache), the heatmap drawn straight from its
  // colour texture where the grass would be (HeatmapRenderer::draw_direct), for the whole pitch
  // `heatmap_pitch`: one pass per redraw, where a composite remade every show while playing
  // and then copied cost two. heatmap_generation then counts the pictures it draws.
  const HeatmapRenderer* heatmap_direct = nullptr;
  ScreenRect heatmap_pitch;
  bool heatmap_swapped = false;
  // Its HeatmapRenderer::render_count, and the texels that differ from the render before it
  // (null: all of them), so a new show redraws only the parts of the pitch that changed.
  int heatmap_render = 0;
  std::shared_ptr<const std::vector<TexelRect>> heatmap_changes;
  // The pitch rectangle cleared to transparent black instead (the static field cache's
  // texture while the heatmap plays: HeatmapRenderer::compose_under lays it under the lines).
  bool pitch_transparent = false;
};
// Framebuffer pixels, top-left origin, half-open: [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
  bool operator==(const PixelRect&) const = default;
};
// The background's pitch rectangle in framebuffer pixels (`scale` of them per ImGui pixel).
PixelRect pitch_pixels(const FieldBackground& background, float scale = 1.0f);
// The whole pitch on screen (not clipped to the view).
ScreenRect pitch_rect(const view::FieldTransform& transform, const model::FieldGeometry& field);
// Needs the current GL context; `framebuffer_height` and `scale` (framebuffer pixels per
// ImGui pixel) map the rectangle to GL's bottom-left origin.
FieldBackground field_background(const view::FieldTransform& transform, const model::FieldGeometry& field);
void clear_field_background(const FieldBackground& background, int framebuffer_height, float scale = 1.0f);
// The heatmap's composite, when the background has one, copied over the pitch rectangle (within
// the scissor box when the scissor test is on); false when there is none.
bool copy_heatmap_composite(const FieldBackground& background, int framebuffer_height, float scale = 1.0f);
// The viridis-like colour the heatmap uses, t in [0, 1] (same polynomial as colormap.frag).
ImU32 viridis(double t);
// The gradient overlay's grid: at the centre of each `spacing`-metre cell of the pitch, the
// direction of grad D (Model 2, field space) for the `defending` side's own goal, drawn to
// 0.7 spacing; strength in [0.15, 1] from log10 |grad D| (the arrow's opacity).
struct GradientArrow {
  model::Vec2 base, tip;
  double strength = 1;
};
std::vector<GradientArrow> gradient_arrows(const model::FieldGeometry& field, model::Side defending, double d_unit,
                                           double spacing);
// The arcs overlay's geometry, exactly the polylines the layer draws: the attacked goal's
// arcs at the fixed angles, the defending side's own goal's too when `own_goal` (the
// Defensive heatmap), and the shooter's own angle.
enum class ArcKind { Attacked, OwnGoal, Shooter };
struct DrawnArc {
  ArcKind kind = ArcKind::Attacked;
  double goal_x = 0;
  double alpha = 0;                 // radians: every point sees the goal's posts under it
  std::vector<model::Vec2> points;  // field metres, at least 2
};
std::vector<DrawnArc> drawn_arcs(const model::WorldState& world, const model::FieldGeometry& field,
                                 const model::PlayerTypes& types, std::optional<model::PlayerRef> selected,
                                 bool own_goal);
// Team colours (rcssmonitor's convention: left yellow, right red).
ImU32 team_colour(model::Side side, bool goalie);

}  // namespace fieldlens::render
