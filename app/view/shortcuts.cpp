#include "app/view/shortcuts.h"

#include "app/view/keys.h"
#include "app/view/playback.h"

namespace fieldlens::view {
namespace {

using Context = ShortcutContext;

void play_pause(Context& c, int) {
  ViewState& v = c.view;
  const std::size_t size = c.source.size();
  if (!v.playing && size > 0 && v.current + 1 >= size) v.current = 0;  // replay
  v.playing = !v.playing && size > 1;
}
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

std::vector<KeyBinding> overlay_bindings() {  // F2..F7: the overlays in the View menu's order
  std::vector<KeyBinding> out;
  for (std::size_t i = 0; i < kKeyedOverlays; ++i)
    out.push_back({key(keys::function_key(2 + static_cast<int>(i))), overlay, static_cast<int>(i)});
  return out;
}

std::vector<Shortcut> make_shortcuts() {
  namespace k = keys;
  const int l = k::letter('L'), r = k::letter('R'), z = k::letter('Z'), o = k::letter('O');
  return {
      {"Space", "play / pause", {{key(k::kSpace), play_pause}}},
      {"Left / Right (Ctrl: 10 shows)", "step",
       {{plain(k::kLeft), step_by, -1}, {ctrl(k::kLeft), step_by, -10}, {plain(k::kRight), step_by, 1},
        {ctrl(k::kRight), step_by, 10}}},
      {"Home / End", "first / last show", {{key(k::kHome), first_show}, {key(k::kEnd), last_show}}},
      {"G / Ctrl+G", "next / previous goal", {{plain(k::letter('G')), goal, 1}, {ctrl(k::letter('G')), goal, -1}}},
      {"Ctrl+Up / Ctrl+Down", "faster / slower (0.25x .. 16x)", {{ctrl(k::kUp), speed, 1}, {ctrl(k::kDown), speed, -1}}},
      {"click, 1..9, 0, - (Ctrl: right team)", "select a player (unum 1..11)", unum_bindings()},
      {"A / L / R", "follow the player nearest the ball (L / R: of the left / right team; again: stop)",
       {{key(k::letter('A')), auto_select, 0}, {plain(l), auto_select, 1}, {plain(r), auto_select, 2}}},
      {"U", "unselect", {{key(k::letter('U')), unselect}}},
      {"wheel / right or middle drag", "zoom about the cursor / pan", {}},
      {"I / Z / X", "fit the pitch / zoom in / zoom out",
       {{key(k::letter('I')), fit_pitch}, {plain(z), zoom, 1}, {plain(k::letter('X')), zoom, -1}}},
      {"Ctrl+R", "swap sides", {{ctrl(r), swap}}},
      {"S / V / O", "stamina bars / view cones / offside lines",
       {{plain(k::letter('S')), toggle, kStamina}, {key(k::letter('V')), toggle, kViewCones},
        {plain(o), toggle, kOffside}}},
      {"F2 .. F7", "overlays: heatmap, arcs, gradient, decisions, zones, trust", overlay_bindings()},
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
      {"right click", "what-if: add a player at the cursor, or remove the one under it", {}},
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

}  // namespace fieldlens::view
