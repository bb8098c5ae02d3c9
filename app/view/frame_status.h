#pragma once
// What passes between the host (window, headless) and the frame each frame, in both
// directions: FrameStatus the host tells the panels about itself, UiRequests what the user
// asked the host to do (menus, shortcuts). Here, below both, so neither includes the other.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/player.h"

namespace fieldlens::view {

class DecisionSeries;
class ShotAnalysis;
class AgentMind;
class BeliefErrorSeries;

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
  const DecisionSeries* decisions = nullptr;
  std::string server_reply;  // the last apply report or server reply, for the menu bar
  // The Analysis panel's shots and summary (app/view/shot_analysis.h), owned by the host.
  const ShotAnalysis* analysis = nullptr;
  // The agents' debug data (File > Open agent logs, --agent-logs): none shows without it.
  const AgentMind* agent = nullptr;
  const BeliefErrorSeries* belief_errors = nullptr;  // the selected agent's, once computed
  std::string agent_status;  // "opening agent logs 12/44", or what went wrong opening
};

// The Analysis panel's click on a shot: its log, the kick's show and cycle there, the shooter
// (app/view/shot_jump.h carries it out).
struct ShotJump {
  std::string file;       // the shot's log (the open log's label for its own shots)
  std::size_t show = 0;   // the kick's show in that log's timeline
  int cycle = 0;
  model::PlayerRef shooter;
  bool heatmap = true;    // turn the heatmap on (the shooter's S field)
  bool operator==(const ShotJump&) const = default;
};

// What the user asked the host to do this frame (menus, shortcuts).
struct UiRequests {
  std::optional<std::string> open_path;
  std::optional<std::string> save_screenshot;  // PNG path
  std::optional<std::array<std::string, 2>> open_sandbox;  // formation names, left and right
  std::optional<std::string> open_scene;  // a what-if scene file (JSON)
  std::optional<std::string> open_agent_logs;  // a folder of TEAM-UNUM.log / .dcl files
  std::optional<std::string> save_scene;  // the shown show + edits as a scene file
  bool connect = false;
  bool disconnect = false;
  bool kick_off = false;
  bool drop_ball = false;
  bool apply_what_if = false;  // send the what-if edits to the live server
  std::optional<std::string> referee_command;  // a drop ball, free kick or card for the live server
  bool toggle_record = false;
  bool toggle_full_screen = false;  // F11
  bool quit = false;
  std::optional<std::size_t> show_earlier_game;  // an index of FrameStatus::earlier_games
  bool back_to_live = false;
  std::optional<ShotJump> show_shot;          // the Analysis panel's click on a shot
  std::optional<std::string> analyse_folder;  // File > Analyse folder
  bool any() const {
    return open_path || save_screenshot || open_sandbox || open_scene || open_agent_logs || save_scene || connect ||
           disconnect || kick_off || drop_ball || apply_what_if || referee_command || toggle_record || toggle_full_screen || quit ||
           show_earlier_game || back_to_live || show_shot || analyse_folder;
  }
};

}  // namespace fieldlens::view
