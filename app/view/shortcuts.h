#pragma once
// Every shortcut, in one table: the keys that fire it (with the modifiers they need), what it
// does, and the line the F1 help and README's key table show for it. The frame dispatches
// pressed keys through it (app/frame/frame_input.cpp), the help panel lists it, and a test
// checks README's table against markdown_key_table(). Rows without bindings are mouse
// gestures: the help lists them here, app/frame/field_mouse.cpp handles them.
#include <string>
#include <vector>

#include "app/view/field_transform.h"
#include "app/view/frame_status.h"
#include "app/view/show_source.h"
#include "app/view/view_state.h"
#include "model/world_state.h"

namespace fieldlens::view {

// Where Ctrl+S and File > Save screenshot write the window's frame (the working folder).
inline constexpr const char* kScreenshotFile = "fieldlens-screenshot.png";

// A modifier a binding needs held, needs released, or does not look at.
enum class Held : unsigned char { Either, Up, Down };

struct KeyChord {
  int key = 0;  // app/view/keys.h
  Held ctrl = Held::Either;
  Held shift = Held::Either;
};
bool matches(const KeyChord& chord, bool ctrl, bool shift);

// What an action may read and change.
struct ShortcutContext {
  ViewState& view;
  const ShowSource& source;
  UiRequests& requests;
  const Viewport& field_viewport;  // this frame's (zooming about its centre)
  const model::WorldState& world;  // the shown world, edits applied (Delete)
  bool live = false;               // the source is a live connection (Space freezes the live edge)
};

struct KeyBinding {
  KeyChord chord;
  void (*action)(ShortcutContext& context, int arg) = nullptr;
  int arg = 0;  // the step, unum or overlay the action is for
};

struct Shortcut {
  std::string keys;  // as the help and README show them: "G / Ctrl+G"
  std::string help;
  std::vector<KeyBinding> bindings;  // empty: a mouse gesture
};

// In the order the help shows them and the frame tries them.
const std::vector<Shortcut>& shortcuts();

// The binding that fires for `key` with those modifiers, if any (no two can: a test checks).
const KeyBinding* binding_for(int key, bool ctrl, bool shift);

// README's key table: the header, the separator and one "| keys | help |" line per row.
std::string markdown_key_table();

// What a menu item does that a key does too: the item's key hint is that key's binding
// (app/view/menu_hints.h), so the menus and the table cannot drift apart.
enum class MenuCommand {
  OpenLog, SaveScreenshot, Overlay /* arg: the overlay's index */, StaminaBars, ViewCones, OffsideLines,
  SidePanel, PlayerTypes, FitPitch, SwapSides, UndoEdit, RedoEdit, ResetSelected, ResetAllEdits, KickOff, BackToLive, Help
};
// The binding that does `command` (the first in the table's order), nullptr if no key does.
const KeyBinding* binding_for_command(MenuCommand command, int arg = 0);

}  // namespace fieldlens::view
