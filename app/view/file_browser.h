#pragma once
// The open dialog's logic, apart from ImGui: a folder's entries (folders first, then the files
// the filter takes, each sorted by name), going up, and the recent folders (those of the recent
// files, newest first). Names are bytes: the dialog shows them safe (text/safe_text.h) and
// opens the real path.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fieldlens::view {

// .rcg / .rcg.gz, .json, every file, agents' TEAM-UNUM.log / .dcl (plain or .gz: a folder of them is opened)
enum class FileFilter { GameLogs, Scenes, Any, AgentLogs };

bool filter_takes(FileFilter filter, std::string_view file_name);

struct BrowserEntry {
  std::string name;  // the bytes of the name, not a display label
  bool folder = false;
  bool operator==(const BrowserEntry&) const = default;
};

struct FolderListing {
  std::filesystem::path folder;
  std::vector<BrowserEntry> entries;
  std::string error;  // the folder could not be read (what was read is kept)
};

// Hidden entries (a leading dot) are left out unless `show_hidden`.
FolderListing list_folder(const std::filesystem::path& folder, FileFilter filter, bool show_hidden = false);

// The folder above (the root stays the root).
std::filesystem::path parent_folder(const std::filesystem::path& folder);

// The folders of `recent_files` (newest first), each once, at most `limit`.
std::vector<std::string> recent_folders(const std::vector<std::string>& recent_files, std::size_t limit = 8);

// What the open dialog keeps between frames: the folder shown and its listing (read again
// only when `stale`: on opening the dialog or changing folder, not every frame).
struct BrowserState {
  std::filesystem::path folder;  // empty: the working folder, on first use
  FolderListing listing;
  bool stale = true;
};

}  // namespace fieldlens::view
