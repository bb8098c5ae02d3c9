#pragma once
// The whole picture, for the GLFW window and the headless EGL context alike: handles the
// frame's input (ImGui io), draws the field layers and the UI into the current framebuffer's
// ImGui draw lists. Call draw() between ImGui::NewFrame() and ImGui::Render().
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/render/cached_layers_inputs.h"
#include "app/render/field_layers.h"
#include "app/render/heatmap_inputs.h"
#include "app/view/show_source.h"
#include "app/view/view_state.h"

namespace fieldlens::view {
class DecisionSeries;
}

namespace fieldlens::render {

class HeatmapRenderer;
class StaticFieldCache;
class HeatmapContours;

// What the host (window, headless) tells the UI about itself.
struct FrameStatus {
  std::string source_label;        // log path or "sample"
  std::string live_status;         // "connected to 127.0.0.1:6000, 2 ms" / "waiting for server ..."
  bool live = false;               // a live connection is the source
  bool server_offer = false;       // a server answered the probe: offer to connect
  bool recording = false;
  std::vector<std::string> recent_files;
  // File > Recent games: the earlier games of this run (labels, valid UTF-8), which one is
  // on screen, and whether the live game can come back ("back to live").
  std::vector<std::string> earlier_games;
  std::optional<std::size_t> shown_earlier_game;
  bool can_go_back_to_live = false;
  // The ball holder's decision per show of the source, for the strip under the scrubber
  // (none: no strip). Computed by the host off the UI thread; read here only.
  const view::DecisionSeries* decisions = nullptr;
  std::string server_reply;  // the last apply report or server reply, for the menu bar
};

// What the user asked the host to do this frame (menus, shortcuts).
struct UiRequests {
  std::optional<std::string> open_path;
  std::optional<std::string> save_screenshot;  // PNG path
  std::optional<std::array<std::string, 2>> open_sandbox;  // formation names, left and right
  std::optional<std::string> open_scene;  // a what-if scene file (JSON)
  std::optional<std::string> save_scene;  // the shown show + edits as a scene file
  bool connect = false;
  bool disconnect = false;
  bool kick_off = false;
  bool drop_ball = false;
  bool apply_what_if = false;  // send the what-if edits to the live server
  bool toggle_record = false;
  bool toggle_full_screen = false;  // F11
  bool quit = false;
  std::optional<std::size_t> show_earlier_game;  // an index of FrameStatus::earlier_games
  bool back_to_live = false;
  bool any() const {
    return open_path || save_screenshot || open_sandbox || open_scene || save_scene || connect ||
           disconnect || kick_off || drop_ball || apply_what_if || toggle_record || toggle_full_screen || quit ||
           show_earlier_game || back_to_live;
  }
};

class FrameRenderer {
 public:
  FrameRenderer();
  ~FrameRenderer();

  UiRequests draw(view::ViewState& view, const view::ShowSource& source, const FrameStatus& status);

  // The field's viewport of the last frame (below the menu, above the timeline).
  const view::Viewport& field_viewport() const { return field_viewport_; }
  // The world drawn last, what-if edits applied (empty world when the source was empty).
  const model::WorldState& world() const { return world_; }
  // The show at the current index as the source has it (no edits).
  const model::WorldState& recorded_world() const { return recorded_; }
  const HeatmapRenderer* heatmap() const { return heatmap_.get(); }
  const HeatmapContours* contours() const { return contours_.get(); }
  // The heatmap's inputs of the last frame (none when the overlay is off or nobody shoots).
  const std::optional<HeatmapInputs>& last_heatmap_inputs() const { return heatmap_inputs_; }
  // True when the last draw changed what the next frame shows (index, camera, overlays ...).
  bool view_changed() const { return view_changed_; }
  // Where the timeline's scrubber was drawn last (zero size without UI): x, y, width, height.
  const std::array<float, 4>& scrubber_rect() const { return scrubber_rect_; }
  // Where the decision strip was drawn last (zero size when none): x, y, width, height.
  const std::array<float, 4>& decision_strip_rect() const { return decision_strip_rect_; }
  // What the host clears before drawing this frame's ImGui lists (see field_layers.h).
  const FieldBackground& background() const { return background_; }
  // The host calls this after ImGui::Render(), before rendering ImGui's draw data, with the
  // bound framebuffer's size: the margin, the grass and (unless the heatmap, which lies under
  // them, is on) the pitch lines, from the static field cache.
  void draw_background(int framebuffer_width, int framebuffer_height, float scale = 1.0f);
  // On by default; the window turns it off (the blit to its back buffer is not a copy).
  void use_static_field_cache(bool on) { static_field_wanted_ = on; }
  // The cache, when the last frame used it (tests).
  const StaticFieldCache* static_field() const { return pitch_cached_ ? static_field_.get() : nullptr; }
  // How many frames drew the layers the cache holds, rather than keeping the last list (tests).
  int cached_layers_drawn() const { return cached_layers_drawn_; }

 private:
  void handle_shortcuts(view::ViewState& view, const view::ShowSource& source, UiRequests& requests);
  void handle_field_mouse(view::ViewState& view, const model::FieldGeometry& field);
  const model::WorldState& fetch_world(const view::ShowSource& source, std::size_t index);
  void apply_what_if(const view::ViewState& view);
  void handle_what_if_keys(view::ViewState& view);
  CachedLayersInputs cached_layers_inputs(const view::ViewState& view, const model::FieldGeometry& field,
                                          const model::PlayerTypes& types, const ImDrawList& draw) const;

  std::vector<std::unique_ptr<FieldLayer>> layers_;
  std::unique_ptr<HeatmapRenderer> heatmap_;
  std::unique_ptr<HeatmapContours> contours_;
  std::optional<HeatmapInputs> heatmap_inputs_;
  view::Viewport field_viewport_;
  model::WorldState recorded_;  // the source's show, cached by index and revision
  model::WorldState world_;     // recorded_ with the view's what-if layer applied
  std::optional<std::size_t> cached_index_;
  std::uint64_t applied_revision_ = 0;
  bool recorded_changed_ = true;
  std::size_t cached_revision_ = 0;
  bool view_changed_ = false;
  std::array<float, 4> scrubber_rect_{};
  std::array<float, 4> decision_strip_rect_{};
  FieldBackground background_;
  std::unique_ptr<ImDrawList> pitch_lines_;  // this frame's pitch lines when pitch_cached_
  std::unique_ptr<StaticFieldCache> static_field_;
  bool pitch_cached_ = false;
  std::optional<CachedLayersInputs> kept_inputs_;  // what the kept list was drawn from (paused)
  int cached_layers_drawn_ = 0;
  bool heatmap_under_cache_ = false;  // playing: the heatmap is laid under the cache's pixels
  ScreenRect heatmap_pitch_;           // the whole pitch on screen, for compose_under
  bool heatmap_swapped_ = false;
  bool static_field_wanted_ = true;
  bool dragging_field_ = false;
  bool press_moved_ = false;  // the left button moved since it went down
  model::Vec2 field_menu_at_ = model::Vec2::Zero();  // the right click that opened the field menu
  std::optional<model::PlayerRef> field_menu_player_;
  std::string open_path_buffer_;
  std::string scene_path_buffer_ = "fieldlens-scene.json";
};

}  // namespace fieldlens::render
