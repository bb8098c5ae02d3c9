#include "app/view/shortcuts.h"

#include "app/view/keys.h"
#include "app/view/playback.h"

namespace fieldlens::view {
namespace {

using Context = ShortcutContext;

// Live, Space at the live edge freezes the view on the show there while the timeline goes on
// filling (time-shift); Space again goes back to the live edge.
void play_pause(Context& c, int) {
  ViewState& v = c.view;
  const std::size_t size = c.source.size();
  if (c.live && (v.live_frozen || v.follow_live || v.current + 1 >= size)) {
    v.playing = false;
    v.live_frozen = !v.live_frozen;
    v.follow_live = !v.live_frozen;
    if (v.follow_live && size > 0) v.current = size - 1;
    return;
  }
  v.reverse = false;
  if (!v.playing && size > 0 && v.current + 1 >= size && !clamped_loop(v.loop, size)) v.current = 0;  // replay
  v.playing = !v.playing && size > 1;
}
// Shift+Space: play backwards (again: pause); from the first show it starts at the last.
void play_backwards(Context& c, int) {
  ViewState& v = c.view;
  const std::size_t size = c.source.size();
  if (v.playing && v.reverse) {
    v.playing = false;
    return;
  }
  if (size > 0 && v.current == 0 && !clamped_loop(v.loop, size)) v.current = size - 1;
  v.reverse = true;
  v.playing = size > 1;
  v.follow_live = false;
  v.live_frozen = false;
}
void loop_end(Context& c, int end) { c.view.loop = loop_with_end(c.view.loop, c.view.current, end != 0, c.source.size()); }
void clear_loop(Context& c, int) { c.view.loop.reset(); }
void step_by(Context& c, int delta) { step(c.view, delta, c.source.size()); }
void first_show(Context& c, int) { seek(c.view, 0, c.source.size()); }
void last_show(Context& c, int) {
  const std::size_t size = c.source.size();
  seek(c.view, size == 0 ? 0 : size - 1, size);
}
void goal(Context& c, int direction) {
  const auto marks = c.source.marks();
  const auto target = direction < 0 ? previous_goal(marks, c.view.current) : next_goal(marks, c.view.current);
  if (!target) return;
  c.view.playing = false;
  seek(c.view, *target, c.source.size());
}
void speed(Context& c, int delta) { change_speed(c.view, delta); }
void select_unum(Context& c, int arg) {  // arg: unum, negative for the right team
  c.view.selected = model::PlayerRef{arg < 0 ? model::Side::Right : model::Side::Left, arg < 0 ? -arg : arg};
  c.view.auto_select = false;
}
// A: the player nearest the ball, L / R: the left / right team's; the same key again stops.
void auto_select(Context& c, int side) {  // 0: either, 1: left, 2: right
  const std::optional<model::Side> s =
      side == 0 ? std::nullopt : std::optional(side == 1 ? model::Side::Left : model::Side::Right);
  const bool same = c.view.auto_select && c.view.auto_select_side == s;
  c.view.auto_select = !same;
  c.view.auto_select_side = s;
}
void unselect(Context& c, int) {
  c.view.selected.reset();
  c.view.auto_select = false;
}
void fit_pitch(Context& c, int) { c.view.camera = fit(c.view.camera); }
void zoom(Context& c, int in) {
  c.view.camera = zoom_about(c.view.camera, c.field_viewport, c.source.geometry(), c.field_viewport.centre(),
                             in > 0 ? 1.25 : 1 / 1.25);
}
void swap(Context& c, int) { c.view.camera = swap_sides(c.view.camera); }
void toggle(Context& c, int which) {
  bool ViewState::*const flags[] = {&ViewState::show_stamina, &ViewState::show_view_cones,
                                    &ViewState::show_offside_lines, &ViewState::show_player_types,
                                    &ViewState::show_help, &ViewState::show_side_panel};
  bool& flag = c.view.*flags[which];
  flag = !flag;
}
enum Toggle { kStamina, kViewCones, kOffside, kPlayerTypes, kHelp, kSidePanel };
void overlay(Context& c, int index) {
  const auto o = static_cast<Overlay>(index);
  if (overlay_implemented(o)) c.view.overlays.set(o, !c.view.overlays[o]);
}
void open_log(Context& c, int) { c.view.show_open_dialog = true; }
void save_screenshot(Context& c, int) { c.requests.save_screenshot = std::string(kScreenshotFile); }
void full_screen(Context& c, int) { c.requests.toggle_full_screen = true; }
void kick_off(Context& c, int) { c.requests.kick_off = true; }
void back_to_live(Context& c, int) {
  c.view.follow_live = true;
  c.view.live_frozen = false;
  if (c.source.size() > 0) c.view.current = c.source.size() - 1;
}
void reset_all_edits(Context& c, int) { c.view.what_if.reset_all(); }
void reset_selected(Context& c, int) {
  if (c.view.selected) c.view.what_if.reset(model::ObjectRef::of(*c.view.selected));
}
void take_off(Context& c, int) {
  ViewState& v = c.view;
  if (!v.selected || !c.world.player(v.selected->side, v.selected->unum).on_pitch()) return;
  v.what_if.remove(*v.selected);
  v.selected.reset();
}
void undo(Context& c, int) { c.view.what_if.undo(); }
void redo(Context& c, int) { c.view.what_if.redo(); }

KeyChord key(int k) { return {k, Held::Either, Held::Either}; }
KeyChord plain(int k) { return {k, Held::Up, Held::Either}; }  // without Ctrl (Ctrl+k is another)
KeyChord ctrl(int k) { return {k, Held::Down, Held::Either}; }

std::vector<KeyBinding> unum_bindings() {  // 1..9, 0, - select unum 1..11 (Ctrl: the right team)
  std::vector<KeyBinding> out;
  for (int unum = 1; unum <= 11; ++unum) {
    const int k = unum <= 9 ? keys::kDigit0 + unum : unum == 10 ? keys::kDigit0 : keys::kMinus;
    out.push_back({plain(k), select_unum, unum});
    out.push_back({ctrl(k), select_unum, -unum});
  }
  return out;
}

std::vector<KeyBinding> overlay_bindings() {  // F2..F7: the model's overlays in the View menu's order
  std::vector<KeyBinding> out;
  for (std::size_t i = 0; i < kOverlayFunctionKeys; ++i)
    out.push_back({key(keys::function_key(2 + static_cast<int>(i))), overlay, static_cast<int>(i)});
  return out;
}

std::vector<Shortcut> make_shortcuts() {
  namespace k = keys;
  const int l = k::letter('L'), r = k::letter('R'), z = k::letter('Z'), o = k::letter('O');
  return {
      {"Space", "play / pause (live, at the live edge: freeze the view while recording goes on; again: back to live)",
       {{{k::kSpace, Held::Either, Held::Up}, play_pause}}},
      {"Shift+Space", "play backwards / pause", {{{k::kSpace, Held::Either, Held::Down}, play_backwards}}},
      {"[ / ] / Backspace", "loop: from / to the current show; clear (Shift+click on the timeline: the nearer end)",
       {{key(k::kLeftBracket), loop_end, 0}, {key(k::kRightBracket), loop_end, 1}, {key(k::kBackspace), clear_loop}}},
      {"Left / Right (Ctrl: 10 shows)", "step",
       {{plain(k::kLeft), step_by, -1}, {ctrl(k::kLeft), step_by, -10}, {plain(k::kRight), step_by, 1},
        {ctrl(k::kRight), step_by, 10}}},
      {"Home / End", "first / last show (live: End goes back to live)", {{key(k::kHome), first_show}, {key(k::kEnd), last_show}}},
      {"G / Ctrl+G", "next / previous goal", {{plain(k::letter('G')), goal, 1}, {ctrl(k::letter('G')), goal, -1}}},
      {"Ctrl+Up / Ctrl+Down", "faster / slower (0.25x .. 16x)", {{ctrl(k::kUp), speed, 1}, {ctrl(k::kDown), speed, -1}}},
      {"click, 1..9, 0, - (Ctrl: right team)", "select a player (unum 1..11)", unum_bindings()},
      {"A / L / R", "follow the player nearest the ball (L / R: of the left / right team; again: stop)",
       {{key(k::letter('A')), auto_select, 0}, {plain(l), auto_select, 1}, {plain(r), auto_select, 2}}},
      {"U", "unselect", {{key(k::letter('U')), unselect}}},
      {"wheel / right or middle drag", "zoom about the cursor / pan", {}},
      {"Shift+right drag", "measure: distance, direction, the ball's travel, the selected player's run there", {}},
      {"I / Z / X", "fit the pitch / zoom in / zoom out",
       {{key(k::letter('I')), fit_pitch}, {plain(z), zoom, 1}, {plain(k::letter('X')), zoom, -1}}},
      {"Ctrl+R", "swap sides", {{ctrl(r), swap}}},
      {"S / V / O", "stamina bars / view cones / offside lines",
       {{plain(k::letter('S')), toggle, kStamina}, {key(k::letter('V')), toggle, kViewCones},
        {plain(o), toggle, kOffside}}},
      {"F2 .. F7", "overlays: heatmap, arcs, gradient, decisions, zones, trust", overlay_bindings()},
      {"T", "trails: the ball's and the selected player's last cycles (length: View menu)",
       {{plain(k::letter('T')), overlay, static_cast<int>(Overlay::Trails)}}},
      {"D / P", "dominant region / pitch control (who gets there first; docs/pitch-control.md)",
       {{plain(k::letter('D')), overlay, static_cast<int>(Overlay::Dominance)},
        {plain(k::letter('P')), overlay, static_cast<int>(Overlay::PitchControl)}}},
      {"M / B", "the selected agent's own drawings / its belief against the truth (with agent logs)",
       {{plain(k::letter('M')), overlay, static_cast<int>(Overlay::Agent)},
        {plain(k::letter('B')), overlay, static_cast<int>(Overlay::Belief)}}},
      {"F9", "side panel (inspector, model parameters): show / hide", {{key(k::function_key(9)), toggle, kSidePanel}}},
      {"Ctrl+O", "open a log", {{ctrl(o), open_log}}},
      {"Ctrl+S", "save a screenshot (fieldlens-screenshot.png)", {{ctrl(k::letter('S')), save_screenshot}}},
      {"F11", "full screen", {{key(k::kF11), full_screen}}},
      {"Ctrl+H", "player-type table", {{ctrl(k::letter('H')), toggle, kPlayerTypes}}},
      {"Ctrl+K", "kick off (live)", {{ctrl(k::letter('K')), kick_off}}},
      {"Ctrl+L", "back to the live edge", {{ctrl(l), back_to_live}}},
      {"F1", "this help", {{key(k::kF1), toggle, kHelp}}},
      {"left drag (wheel while dragging: turn the body)", "what-if: move a player or the ball", {}},
      {"Esc / Shift+Esc", "what-if: reset all edits / the selected player's",
       {{{k::kEscape, Held::Either, Held::Up}, reset_all_edits}, {{k::kEscape, Held::Either, Held::Down}, reset_selected}}},
      {"Ctrl+Z / Ctrl+Y", "what-if: undo / redo an edit", {{ctrl(z), undo}, {ctrl(k::letter('Y')), redo}}},
      {"right click", "what-if: add a player at the cursor, or remove the one under it; live: drop ball, free kick "
                      "left / right there, yellow / red card to the selected player",
       {}},
      {"Delete", "what-if: take the selected player off the pitch", {{key(k::kDelete), take_off}}},
  };
}

bool held_matches(Held held, bool down) { return held == Held::Either || (held == Held::Down) == down; }

}  // namespace

bool matches(const KeyChord& chord, bool ctrl, bool shift) {
  return held_matches(chord.ctrl, ctrl) && held_matches(chord.shift, shift);
}

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> table = make_shortcuts();
  return table;
}

const KeyBinding* binding_for(int key, bool ctrl, bool shift) {
  for (const Shortcut& s : shortcuts())
    for (const KeyBinding& b : s.bindings)
      if (b.chord.key == key && matches(b.chord, ctrl, shift)) return &b;
  return nullptr;
}

std::string markdown_key_table() {
  std::string out = "| key | action |\n|---|---|\n";
  for (const Shortcut& s : shortcuts()) out += "| " + s.keys + " | " + s.help + " |\n";
  return out;
}

const KeyBinding* binding_for_command(MenuCommand command, int arg) {
  struct Does {
    void (*action)(Context&, int);
    int arg;
  };
  const auto does = [arg](MenuCommand c) -> Does {
    switch (c) {
      case MenuCommand::OpenLog: return {open_log, 0};
      case MenuCommand::SaveScreenshot: return {save_screenshot, 0};
      case MenuCommand::Overlay: return {overlay, arg};
      case MenuCommand::StaminaBars: return {toggle, kStamina};
      case MenuCommand::ViewCones: return {toggle, kViewCones};
      case MenuCommand::OffsideLines: return {toggle, kOffside};
      case MenuCommand::SidePanel: return {toggle, kSidePanel};
      case MenuCommand::PlayerTypes: return {toggle, kPlayerTypes};
      case MenuCommand::FitPitch: return {fit_pitch, 0};
      case MenuCommand::SwapSides: return {swap, 0};
      case MenuCommand::UndoEdit: return {undo, 0};
      case MenuCommand::RedoEdit: return {redo, 0};
      case MenuCommand::ResetSelected: return {reset_selected, 0};
      case MenuCommand::ResetAllEdits: return {reset_all_edits, 0};
      case MenuCommand::KickOff: return {kick_off, 0};
      case MenuCommand::BackToLive: return {back_to_live, 0};
      case MenuCommand::Help: return {toggle, kHelp};
    }
    return {nullptr, 0};
  };
  const Does want = does(command);
  for (const Shortcut& s : shortcuts())
    for (const KeyBinding& b : s.bindings)
      if (b.action == want.action && b.arg == want.arg) return &b;
  return nullptr;
}

}  // namespace fieldlens::view
