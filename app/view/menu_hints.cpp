#include "app/view/menu_hints.h"

#include "app/view/keys.h"

namespace fieldlens::view {
namespace {

std::string key_name(int key) {
  namespace k = keys;
  if ((key >= 'A' && key <= 'Z') || (key >= '0' && key <= '9')) return std::string(1, static_cast<char>(key));
  if (key >= k::kF1 && key <= k::function_key(10)) {
    std::string name = "F";  // not "F" + to_string(): g++ 12 warns -Wrestrict on it
    name += std::to_string(key - k::kF1 + 1);
    return name;
  }
  switch (key) {
    case k::kF11: return "F11";
    case k::kSpace: return "Space";
    case k::kMinus: return "-";
    case k::kEscape: return "Esc";
    case k::kEnter: return "Enter";
    case k::kTab: return "Tab";
    case k::kBackspace: return "Backspace";
    case k::kInsert: return "Insert";
    case k::kDelete: return "Delete";
    case k::kLeft: return "Left";
    case k::kRight: return "Right";
    case k::kUp: return "Up";
    case k::kDown: return "Down";
    case k::kPageUp: return "PageUp";
    case k::kPageDown: return "PageDown";
    case k::kHome: return "Home";
    case k::kEnd: return "End";
  }
  std::string name = "key ";
  name += std::to_string(key);
  return name;
}

}  // namespace

std::string chord_label(const KeyChord& chord) {
  std::string out;
  if (chord.ctrl == Held::Down) out += "Ctrl+";
  if (chord.shift == Held::Down) out += "Shift+";
  out += key_name(chord.key);
  return out;
}

std::string menu_key_hint(MenuCommand command, int arg) {
  const KeyBinding* b = binding_for_command(command, arg);
  return b ? chord_label(b->chord) : std::string();
}

}  // namespace fieldlens::view
