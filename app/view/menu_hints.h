#pragma once
// The key hints the menus show beside their items ("Ctrl+O", "Shift+Esc", "F4"), written
// from the shortcut table's bindings (app/view/shortcuts.h), never typed by hand.
#include <string>

#include "app/view/shortcuts.h"

namespace fieldlens::view {

// How `chord` is pressed: the modifiers it needs down, then the key ("Ctrl+Z", "Esc", "F9").
std::string chord_label(const KeyChord& chord);

// The hint for the menu item that does `command` (arg: the overlay's index); "" if no key does.
std::string menu_key_hint(MenuCommand command, int arg = 0);

}  // namespace fieldlens::view
