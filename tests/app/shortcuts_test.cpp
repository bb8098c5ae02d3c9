// The shortcut table (app/view/shortcuts.h): README's key table is its text, no two bindings
// fire for the same keys, and the bindings do what their rows say.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "app/view/keys.h"
#include "app/view/menu_hints.h"
#include "app/view/shortcuts.h"
#include "scene.h"

namespace fieldlens::view {
namespace {

// The table under README's "Keys (as in ..." line: its lines from "| key | action |" to the
// first line that is not a table row.
std::string readme_key_table(const std::string& readme) {
  std::istringstream in(readme);
  std::string line, table;
  bool in_section = false, in_table = false;
  while (std::getline(in, line)) {
    if (!in_section) {
      in_section = line.rfind("Keys (as in", 0) == 0;
      continue;
    }
    if (!in_table) in_table = line == "| key | action |";
    if (!in_table) continue;
    if (line.empty() || line[0] != '|') break;
    table += line + "\n";
  }
  return table;
}

TEST(Shortcuts, ReadmeKeyTableIsTheShortcutTable) {
  std::ifstream file(std::string(FIELDLENS_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(file) << "cannot read README.md in " << FIELDLENS_SOURCE_DIR;
  std::ostringstream text;
  text << file.rdbuf();
  const std::string table = readme_key_table(text.str());
  ASSERT_FALSE(table.empty()) << "README.md has no key table under \"Keys (as in ...\"";
  EXPECT_EQ(table, markdown_key_table()) << "README's key table should read (view::markdown_key_table()):\n"
                                         << markdown_key_table();
}

TEST(Shortcuts, NoTwoBindingsFireForTheSameKeys) {
  std::vector<std::pair<const Shortcut*, const KeyBinding*>> all;
  for (const Shortcut& s : shortcuts())
    for (const KeyBinding& b : s.bindings) all.emplace_back(&s, &b);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const KeyChord& a = all[i].second->chord;
      const KeyChord& b = all[j].second->chord;
      if (a.key != b.key) continue;
      for (const bool ctrl : {false, true})
        for (const bool shift : {false, true})
          EXPECT_FALSE(matches(a, ctrl, shift) && matches(b, ctrl, shift))
              << "key " << a.key << (ctrl ? " with Ctrl" : "") << (shift ? " with Shift" : "") << " fires both \""
              << all[i].first->keys << "\" and \"" << all[j].first->keys << "\"";
    }
}

// A row without bindings is a mouse gesture; a binding that needs Ctrl or Shift says so.
TEST(Shortcuts, EachRowSaysWhatFiresIt) {
  for (const Shortcut& s : shortcuts()) {
    EXPECT_FALSE(s.help.empty()) << s.keys;
    if (s.bindings.empty()) {
      const bool mouse = s.keys.find("click") != std::string::npos || s.keys.find("drag") != std::string::npos ||
                         s.keys.find("wheel") != std::string::npos;
      EXPECT_TRUE(mouse) << "\"" << s.keys << "\" has no key bound and names no mouse gesture";
    }
    for (const KeyBinding& b : s.bindings) {
      EXPECT_NE(b.action, nullptr) << s.keys;
      if (b.chord.ctrl == Held::Down) {
        EXPECT_NE(s.keys.find("Ctrl"), std::string::npos) << s.keys;
      }
      if (b.chord.shift == Held::Down) {
        EXPECT_NE(s.keys.find("Shift"), std::string::npos) << s.keys;
      }
    }
  }
}

class ShortcutActions : public ::testing::Test {
 protected:
  ShortcutActions() {
    std::vector<model::WorldState> worlds;
    for (int i = 0; i < 30; ++i) worlds.push_back(testing::attack_scene(100 + i));
    source_ = std::make_unique<WorldListSource>(worlds, model::FieldGeometry{}, testing::three_types());
  }
  bool press(int key, bool ctrl = false, bool shift = false) {
    const KeyBinding* b = binding_for(key, ctrl, shift);
    if (!b) return false;
    const model::WorldState world = source_->world(view_.current);
    ShortcutContext context{view_, *source_, requests_, viewport_, world, live_};
    b->action(context, b->arg);
    return true;
  }

  std::unique_ptr<WorldListSource> source_;
  ViewState view_;
  UiRequests requests_;
  Viewport viewport_{{0, 20}, {1280, 700}};
  bool live_ = false;
};

TEST_F(ShortcutActions, ArrowsStepOneShowAndTenWithCtrl) {
  ASSERT_TRUE(press(keys::kRight));
  EXPECT_EQ(view_.current, 1u);
  ASSERT_TRUE(press(keys::kRight, /*ctrl=*/true));
  EXPECT_EQ(view_.current, 11u);
  ASSERT_TRUE(press(keys::kLeft, true));
  EXPECT_EQ(view_.current, 1u);
  ASSERT_TRUE(press(keys::kEnd));
  EXPECT_EQ(view_.current, 29u);
}

TEST_F(ShortcutActions, DigitsSelectTheLeftTeamAndWithCtrlTheRight) {
  ASSERT_TRUE(press(keys::kDigit0 + 7));
  EXPECT_EQ(view_.selected, (model::PlayerRef{model::Side::Left, 7}));
  ASSERT_TRUE(press(keys::kMinus, true));
  EXPECT_EQ(view_.selected, (model::PlayerRef{model::Side::Right, 11}));
  ASSERT_TRUE(press(keys::kDigit0));
  EXPECT_EQ(view_.selected, (model::PlayerRef{model::Side::Left, 10}));
}

TEST_F(ShortcutActions, LetterAndCtrlLetterAreDifferentShortcuts) {
  ASSERT_TRUE(press(keys::letter('R')));  // auto-select the right team's player nearest the ball
  EXPECT_TRUE(view_.auto_select);
  EXPECT_EQ(view_.auto_select_side, model::Side::Right);
  EXPECT_FALSE(view_.camera.swapped);
  ASSERT_TRUE(press(keys::letter('R'), true));  // swap sides
  EXPECT_TRUE(view_.camera.swapped);
  ASSERT_TRUE(press(keys::letter('R')));  // the same key again stops following
  EXPECT_FALSE(view_.auto_select);
  ASSERT_TRUE(press(keys::kF11));
  EXPECT_TRUE(requests_.toggle_full_screen);
  EXPECT_FALSE(press(keys::letter('Y')));  // Y alone is not bound (Ctrl+Y: redo)
}

TEST_F(ShortcutActions, ShiftEscResetsTheSelectedPlayerAndEscEverything) {
  const model::WorldState world = source_->world(0);
  for (const int unum : {9, 5}) {
    const model::ObjectRef player = model::ObjectRef::of(model::PlayerRef{model::Side::Left, unum});
    view_.what_if.begin_drag(player, world.player(model::Side::Left, unum).position, world);
    view_.what_if.drag_to({0, 10.0 * unum});
    view_.what_if.end_drag();
  }
  view_.selected = model::PlayerRef{model::Side::Left, 9};
  ASSERT_TRUE(press(keys::kEscape, false, /*shift=*/true));
  EXPECT_FALSE(view_.what_if.layer().is_edited(model::ObjectRef::of(model::PlayerRef{model::Side::Left, 9})));
  EXPECT_TRUE(view_.what_if.layer().is_edited(model::ObjectRef::of(model::PlayerRef{model::Side::Left, 5})));
  ASSERT_TRUE(press(keys::kEscape));
  EXPECT_TRUE(view_.what_if.empty());
}

TEST_F(ShortcutActions, ShiftSpacePlaysBackwardsAndSpaceForwards) {
  view_.current = 10;
  ASSERT_TRUE(press(keys::kSpace, false, /*shift=*/true));
  EXPECT_TRUE(view_.playing);
  EXPECT_TRUE(view_.reverse);
  ASSERT_TRUE(press(keys::kSpace, false, true));  // again: pause
  EXPECT_FALSE(view_.playing);
  ASSERT_TRUE(press(keys::kSpace));
  EXPECT_TRUE(view_.playing);
  EXPECT_FALSE(view_.reverse);
  // From the first show, backwards starts at the last.
  view_.playing = false;
  view_.current = 0;
  ASSERT_TRUE(press(keys::kSpace, false, true));
  EXPECT_EQ(view_.current, 29u);
}

TEST_F(ShortcutActions, BracketsSetTheLoopAndBackspaceClearsIt) {
  view_.current = 5;
  ASSERT_TRUE(press(keys::kLeftBracket));
  view_.current = 12;
  ASSERT_TRUE(press(keys::kRightBracket));
  EXPECT_EQ(view_.loop, (LoopRange{5, 12}));
  ASSERT_TRUE(press(keys::kBackspace));
  EXPECT_FALSE(view_.loop);
}

// Live: Space at the live edge freezes the view on that show (follow_live off, so new shows
// no longer move it); Space again, or End, goes back to the live edge.
TEST_F(ShortcutActions, SpaceAtTheLiveEdgeFreezesAndSpaceOrEndGoesBackToLive) {
  live_ = true;
  view_.current = 29;
  view_.follow_live = true;
  ASSERT_TRUE(press(keys::kSpace));
  EXPECT_TRUE(view_.live_frozen);
  EXPECT_FALSE(view_.follow_live);
  EXPECT_FALSE(view_.playing);
  EXPECT_EQ(view_.current, 29u);
  view_.current = 20;  // the live edge moved on meanwhile: back to it
  ASSERT_TRUE(press(keys::kSpace));
  EXPECT_FALSE(view_.live_frozen);
  EXPECT_TRUE(view_.follow_live);
  EXPECT_EQ(view_.current, 29u);
  ASSERT_TRUE(press(keys::kSpace));
  ASSERT_TRUE(press(keys::kEnd));
  EXPECT_FALSE(view_.live_frozen);
  EXPECT_TRUE(view_.follow_live);
  // Scrubbed back (not at the edge, not frozen): Space plays from there, as for a log.
  view_.follow_live = false;
  view_.current = 3;
  ASSERT_TRUE(press(keys::kSpace));
  EXPECT_TRUE(view_.playing);
  EXPECT_EQ(view_.current, 3u);
}

TEST_F(ShortcutActions, TTogglesTheTrailsAndTheModelOverlaysKeepF2ToF7) {
  ASSERT_TRUE(press(keys::letter('T')));
  EXPECT_TRUE(view_.overlays[Overlay::Trails]);
  EXPECT_EQ(menu_key_hint(MenuCommand::Overlay, static_cast<int>(Overlay::Trails)), "T");
  EXPECT_EQ(menu_key_hint(MenuCommand::Overlay, static_cast<int>(Overlay::Heatmap)), "F2");
  EXPECT_EQ(menu_key_hint(MenuCommand::Overlay, static_cast<int>(Overlay::Trust)), "F7");
  ASSERT_TRUE(press(keys::function_key(7)));
  EXPECT_TRUE(view_.overlays[Overlay::Trust]);
  EXPECT_FALSE(press(keys::function_key(8)));
}

}  // namespace
}  // namespace fieldlens::view
