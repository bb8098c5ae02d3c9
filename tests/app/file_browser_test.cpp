// The open dialog's logic: listing, the .rcg / .rcg.gz filter, sorting, going up, the recent
// folders; names that are not UTF-8 are kept as bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "app/view/file_browser.h"

namespace fieldlens::view {
namespace {

class FileBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("fieldlens_file_browser_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "b_games");
    std::filesystem::create_directories(dir / "A_old");
    std::filesystem::create_directories(dir / ".hidden_folder");
    for (const char* name : {"z.rcg", "m.rcg.gz", "a.rcg", "notes.txt", "scene.json", ".hidden.rcg", "x.rcg.gz.part",
                             "latin1-\xE9.rcg"})
      std::ofstream(dir / name) << "";
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

std::vector<std::string> names(const FolderListing& l) {
  std::vector<std::string> out;
  for (const BrowserEntry& e : l.entries) out.push_back((e.folder ? "/" : "") + e.name);
  return out;
}

TEST_F(FileBrowser, FoldersFirstThenTheGameLogsEachByName) {
  const FolderListing l = list_folder(dir, FileFilter::GameLogs);
  EXPECT_TRUE(l.error.empty()) << l.error;
  EXPECT_EQ(names(l),
            (std::vector<std::string>{"/A_old", "/b_games", "a.rcg", "latin1-\xE9.rcg", "m.rcg.gz", "z.rcg"}));
}

TEST_F(FileBrowser, OtherFiltersAndHiddenEntries) {
  EXPECT_EQ(names(list_folder(dir, FileFilter::Scenes)),
            (std::vector<std::string>{"/A_old", "/b_games", "scene.json"}));
  const auto all = names(list_folder(dir, FileFilter::Any, /*show_hidden=*/true));
  EXPECT_EQ(all.size(), 11u);
  EXPECT_EQ(all.front(), "/.hidden_folder");
}

TEST_F(FileBrowser, AMissingFolderSaysSoAndListsNothing) {
  const FolderListing l = list_folder(dir / "nonexistent", FileFilter::GameLogs);
  EXPECT_TRUE(l.entries.empty());
  EXPECT_NE(l.error.find("nonexistent"), std::string::npos) << l.error;
}

TEST(FileBrowserPaths, GoingUpStopsAtTheRoot) {
  EXPECT_EQ(parent_folder("/a/b"), std::filesystem::path("/a"));
  EXPECT_EQ(parent_folder("/a/b/"), std::filesystem::path("/a"));
  EXPECT_EQ(parent_folder("/a"), std::filesystem::path("/"));
  EXPECT_EQ(parent_folder("/"), std::filesystem::path("/"));
}

TEST(FileBrowserPaths, RecentFoldersAreTheRecentFilesFoldersNewestFirstOnce) {
  EXPECT_EQ(recent_folders({"/logs/a.rcg", "/other/b.rcg.gz", "/logs/c.rcg", "d.rcg"}),
            (std::vector<std::string>{"/logs", "/other"}));
  EXPECT_EQ(recent_folders({"/1/a", "/2/a", "/3/a"}, 2), (std::vector<std::string>{"/1", "/2"}));
}

}  // namespace
}  // namespace fieldlens::view

namespace fieldlens::view {
namespace {

// File > Open agent logs lists librcsc's agent files (plain or .gz) in the folder it opens.
TEST(FileBrowserAgentLogs, TheAgentLogsFilterTakesLibrcscNamesOnly) {
  for (const char* name : {"HeliosL-1.log", "HeliosR-11.dcl.gz", "My-Team-coach.log.gz"})
    EXPECT_TRUE(filter_takes(FileFilter::AgentLogs, name)) << name;
  for (const char* name : {"game.rcg.gz", "HeliosL-12.log", "notes.log", "HeliosL-1.txt"})
    EXPECT_FALSE(filter_takes(FileFilter::AgentLogs, name)) << name;
}

}  // namespace
}  // namespace fieldlens::view
