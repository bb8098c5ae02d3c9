// File > Save scene's logic (app/view/save_dialog.h): the name becomes a .json path in the
// folder shown, what cannot be written is said, and a file that exists is written over only
// after a yes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "app/view/save_dialog.h"

namespace fieldlens::view {
namespace {

namespace fs = std::filesystem;

class SaveDialog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("fieldlens_save_dialog_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "scenes");
    std::ofstream(dir / "kept.json") << "{}";
    state.browser.folder = dir;
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  SaveDialogState state;
};

TEST_F(SaveDialog, ANewNameSavesAtOnceWithTheExtensionAdded) {
  state.name = "corner";
  EXPECT_EQ(press_save(state, ".json"), dir / "corner.json");
  EXPECT_TRUE(state.problem.empty());
  EXPECT_FALSE(state.overwrite);
  state.name = "corner.json";  // not doubled
  EXPECT_EQ(press_save(state, ".json"), dir / "corner.json");
  state.name = "scenes/free kick";  // a path below the folder shown
  EXPECT_EQ(press_save(state, ".json"), dir / "scenes" / "free kick.json");
  state.name = (dir / "scenes" / "abs").string();  // an absolute path as typed
  EXPECT_EQ(press_save(state, ".json"), dir / "scenes" / "abs.json");
}

TEST_F(SaveDialog, AnExistingFileIsWrittenOverOnlyAfterYes) {
  state.name = "kept";
  EXPECT_EQ(press_save(state, ".json"), std::nullopt);
  ASSERT_TRUE(state.overwrite);
  EXPECT_EQ(*state.overwrite, dir / "kept.json");
  EXPECT_EQ(answer_overwrite(state, false), std::nullopt);  // no: back to the name
  EXPECT_FALSE(state.overwrite);
  EXPECT_EQ(press_save(state, ".json"), std::nullopt);
  EXPECT_EQ(answer_overwrite(state, true), dir / "kept.json");
  EXPECT_FALSE(state.overwrite);
}

TEST_F(SaveDialog, WhatCannotBeAFileThereIsSaidAndNothingSaves) {
  for (const std::string& name : {std::string(""), std::string("scenes/"), std::string("missing/x"),
                                  std::string("kept.json/x")}) {
    state.name = name;
    EXPECT_EQ(press_save(state, ".json"), std::nullopt) << name;
    EXPECT_FALSE(state.problem.empty()) << name;
    EXPECT_FALSE(state.overwrite) << name;
  }
  fs::create_directories(dir / "folder.json");  // a folder with the file's name
  state.name = "folder";
  EXPECT_EQ(press_save(state, ".json"), std::nullopt);
  EXPECT_NE(state.problem.find("is a folder"), std::string::npos) << state.problem;
}

TEST_F(SaveDialog, AClickedFileGivesItsNameAndAFolderIsGoneInto) {
  const FolderListing listing = list_folder(dir, FileFilter::Scenes);
  ASSERT_EQ(listing.entries.size(), 2u);  // scenes/, kept.json
  state.name = "typed";
  state.problem = "an old problem";
  click_entry(state, listing.entries[1]);
  EXPECT_EQ(state.name, "kept.json");
  EXPECT_TRUE(state.problem.empty());
  state.browser.stale = false;
  click_entry(state, listing.entries[0]);
  EXPECT_EQ(state.browser.folder, dir / "scenes");
  EXPECT_TRUE(state.browser.stale);
  EXPECT_EQ(state.name, "kept.json");  // the name stays for the new folder
  EXPECT_EQ(press_save(state, ".json"), dir / "scenes" / "kept.json");
}

}  // namespace
}  // namespace fieldlens::view
