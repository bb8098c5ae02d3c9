// The menus' key hints (app/view/menu_hints.h) come from the shortcut table: each names the
// keys that fire the item's own action, as its table row (the F1 help, README) shows them.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/view/keys.h"
#include "app/view/menu_hints.h"
#include "app/view/shortcuts.h"

namespace fieldlens::view {
namespace {

struct Item {
  MenuCommand command;
  int arg;
  const char* what;
};
// Every menu item with a key (app/ui/main_menu.cpp, the timeline's "go live" button).
const Item kItems[] = {
    {MenuCommand::OpenLog, 0, "File > Open log"},        {MenuCommand::SaveScreenshot, 0, "File > Save screenshot"},
    {MenuCommand::StaminaBars, 0, "View > Stamina bars"}, {MenuCommand::ViewCones, 0, "View > View cones"},
    {MenuCommand::OffsideLines, 0, "View > Offside"},     {MenuCommand::SidePanel, 0, "View > Side panel"},
    {MenuCommand::PlayerTypes, 0, "View > Player types"}, {MenuCommand::FitPitch, 0, "View > Fit pitch"},
    {MenuCommand::SwapSides, 0, "View > Swap sides"},     {MenuCommand::UndoEdit, 0, "What-if > Undo"},
    {MenuCommand::RedoEdit, 0, "What-if > Redo"},         {MenuCommand::ResetSelected, 0, "What-if > Reset selected"},
    {MenuCommand::ResetAllEdits, 0, "What-if > Reset all"}, {MenuCommand::KickOff, 0, "Server > Kick off"},
    {MenuCommand::BackToLive, 0, "go live"},              {MenuCommand::Help, 0, "Help > Shortcuts"},
};

// The chord a hint names, read back: "Ctrl+Shift+X" -> modifiers and the rest.
struct Pressed {
  bool ctrl = false, shift = false;
  std::string key;
};
Pressed read_hint(std::string hint) {
  Pressed p;
  for (const auto& [prefix, flag] : {std::pair{"Ctrl+", &p.ctrl}, std::pair{"Shift+", &p.shift}})
    if (hint.rfind(prefix, 0) == 0) {
      *flag = true;
      hint.erase(0, std::string(prefix).size());
    }
  p.key = hint;
  return p;
}

TEST(MenuHints, EachHintFiresItsOwnItemsBindingAndIsWhatItsRowSays) {
  for (const Item& item : kItems) {
    const KeyBinding* binding = binding_for_command(item.command, item.arg);
    ASSERT_NE(binding, nullptr) << item.what << ": no key does it";
    const std::string hint = menu_key_hint(item.command, item.arg);
    ASSERT_FALSE(hint.empty()) << item.what;
    // Pressing what the hint says, with just those modifiers, fires this very binding.
    const Pressed p = read_hint(hint);
    EXPECT_EQ(binding_for(binding->chord.key, p.ctrl, p.shift), binding) << item.what << ": " << hint;
    EXPECT_EQ(chord_label({binding->chord.key, Held::Either, Held::Either}), p.key) << item.what;
    // The row that holds the binding shows the same keys (F1 help, README).
    for (const Shortcut& s : shortcuts())
      for (const KeyBinding& b : s.bindings)
        if (&b == binding) {
          EXPECT_NE(s.keys.find(hint), std::string::npos) << item.what << ": " << s.keys;
        }
  }
}

TEST(MenuHints, EveryOverlayHasItsOwnKeyAndTheModelOnesAreF2On) {
  std::set<std::string> seen;
  int next_function_key = 2;
  for (std::size_t i = 0; i < kOverlayNames.size(); ++i) {
    const std::string hint = menu_key_hint(MenuCommand::Overlay, static_cast<int>(i));
    const KeyBinding* b = binding_for_command(MenuCommand::Overlay, static_cast<int>(i));
    ASSERT_NE(b, nullptr) << kOverlayNames[i];
    EXPECT_EQ(hint, chord_label(b->chord)) << kOverlayNames[i];
    EXPECT_TRUE(seen.insert(hint).second) << kOverlayNames[i] << " shares " << hint;
    if (static_cast<Overlay>(i) <= Overlay::Trust) {
      EXPECT_EQ(hint, "F" + std::to_string(next_function_key++)) << kOverlayNames[i];
    }
  }
  EXPECT_EQ(menu_key_hint(MenuCommand::Overlay, static_cast<int>(kOverlayNames.size())), "");
}

TEST(MenuHints, ChordsAreWrittenAsTheTableWritesThem) {
  EXPECT_EQ(chord_label({keys::letter('O'), Held::Down, Held::Either}), "Ctrl+O");
  EXPECT_EQ(chord_label({keys::kEscape, Held::Either, Held::Down}), "Shift+Esc");
  EXPECT_EQ(chord_label({keys::kEscape, Held::Either, Held::Up}), "Esc");
  EXPECT_EQ(chord_label({keys::function_key(9), Held::Either, Held::Either}), "F9");
  EXPECT_EQ(chord_label({keys::kF11, Held::Up, Held::Up}), "F11");
  EXPECT_EQ(chord_label({keys::kDigit0 + 7, Held::Down, Held::Either}), "Ctrl+7");
}

}  // namespace
}  // namespace fieldlens::view
