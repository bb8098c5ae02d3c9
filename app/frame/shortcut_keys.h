#pragma once
// The frame's keyboard: each key ImGui saw pressed this frame (repeats included) fires the
// binding of the shortcut table (app/view/shortcuts.h) that matches the held modifiers,
// unless a text box has the keyboard.
#include "app/view/shortcuts.h"

namespace fieldlens::frame {

void handle_shortcut_keys(view::ShortcutContext& context);

}  // namespace fieldlens::frame
