#include "app/frame/shortcut_keys.h"

#include "imgui.h"

namespace fieldlens::frame {

void handle_shortcut_keys(view::ShortcutContext& context) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  for (const view::Shortcut& shortcut : view::shortcuts())
    for (const view::KeyBinding& binding : shortcut.bindings)
      if (ImGui::IsKeyPressed(binding.chord.key, true) && view::matches(binding.chord, io.KeyCtrl, io.KeyShift))
        binding.action(context, binding.arg);
}

}  // namespace fieldlens::frame
